"""seakeep_model.motion"""
