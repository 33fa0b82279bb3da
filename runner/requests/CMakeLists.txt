# finwing_requests: every request's keys by name (runner/requests/requests.h),
# for `finwing keys`, the Python package and the docs' key tables.
add_library(finwing_requests STATIC
  requests.cc
)
target_include_directories(finwing_requests PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(finwing_requests
  PUBLIC finwing_tunnel finwing_sweep finwing_run finwing_model_files nlohmann_json::nlohmann_json
  PRIVATE finwing_flags)
