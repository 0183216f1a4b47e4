# The command-line tool links against the C ABI only, as any user's program would.
add_executable(kpmp_cli kpmp_cli.cpp)
set_target_properties(kpmp_cli PROPERTIES OUTPUT_NAME kpmp)
target_link_libraries(kpmp_cli PRIVATE kpmp)
target_compile_options(kpmp_cli PRIVATE -Wall -Wextra)
install(TARGETS kpmp_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
