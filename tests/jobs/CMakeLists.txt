tailsweep_test(jobs/spec_test.cpp LIBS tailsweep::jobs)
tailsweep_test(jobs/progress_test.cpp LIBS tailsweep::jobs)
tailsweep_test(jobs/runner_test.cpp LIBS tailsweep::jobs)
tailsweep_test(jobs/journal_test.cpp LIBS tailsweep::jobs ZLIB::ZLIB)
