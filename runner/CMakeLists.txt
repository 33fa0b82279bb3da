# The runner: one library per domain, each with its tests, and the command
# line on top (runner/cli). A domain uses only the domains listed before it.
add_subdirectory(output)
add_subdirectory(run)
add_subdirectory(analytic)
add_subdirectory(compare)
add_subdirectory(averaging)
add_subdirectory(sweep)
add_subdirectory(optimize)
add_subdirectory(tunnel)
add_subdirectory(attach)
add_subdirectory(requests)
add_subdirectory(cli)
