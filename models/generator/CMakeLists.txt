# The tests of the model files finwing model writes (finwing_models is
# models/CMakeLists.txt's).
finwing_gtest(model_file_test LABEL model LINK finwing_models)
