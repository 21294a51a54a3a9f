"""seakeep_model.strip"""
