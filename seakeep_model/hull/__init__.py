"""seakeep_model.hull"""
