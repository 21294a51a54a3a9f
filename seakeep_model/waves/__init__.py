"""seakeep_model.waves"""
