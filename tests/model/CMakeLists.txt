tailsweep_test(model/json_file_test.cpp LIBS tailsweep::model)
tailsweep_test(model/vehicle_test.cpp LIBS tailsweep::model)
tailsweep_test(model/dynamics_test.cpp LIBS tailsweep::model)
tailsweep_test(model/rates_jacobian_test.cpp LIBS tailsweep::model)
