# The CTest fixture `quick_report` (tests/CMakeLists.txt): one `usv report --quick` run afresh
# into OUT, read by the tests that need a whole report, so that the suite pays for it once.
#   cmake -D USV=<usv program> -D OUT=<folder> -P quick_report.cmake
if(NOT USV OR NOT OUT)
  message(FATAL_ERROR "quick_report.cmake: pass -D USV=<usv program> -D OUT=<folder>")
endif()
file(REMOVE_RECURSE ${OUT})
execute_process(
  COMMAND ${USV} report --quick --seeds 1 --jobs 2 --threads 1 --out ${OUT}/report
          --runs ${OUT}/runs
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "usv report --quick exited with ${status}")
endif()
