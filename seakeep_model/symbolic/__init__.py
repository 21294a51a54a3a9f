"""seakeep_model.symbolic"""
