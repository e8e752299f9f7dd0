tailsweep_layer(engine
  SOURCES src/trim.cpp src/trim_residual.cpp src/damped_newton.cpp src/trim_search.cpp
          src/trim_curve.cpp src/trim_fast.cpp src/trim_paper.cpp src/envelope.cpp
          src/transition_setup.cpp src/transition_problem.cpp src/nnls.cpp src/row_gram.cpp src/dense_qp.cpp src/transition_sqp.cpp src/transition.cpp src/comparison.cpp src/corridor.cpp
          src/trim_partials.cpp src/corridor_sensitivity.cpp src/setup_sensitivity.cpp src/transition_sensitivity.cpp
  DEPS tailsweep::model NLopt::nlopt)
