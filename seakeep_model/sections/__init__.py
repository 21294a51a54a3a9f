"""seakeep_model.sections"""
