"""seakeep_model.analysis"""
