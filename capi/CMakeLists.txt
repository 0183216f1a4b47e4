add_library(kpmp SHARED kpmp_capi.cpp live_world_capi.cpp robustness_capi.cpp)
add_library(kpmp::kpmp ALIAS kpmp)
target_compile_definitions(kpmp PRIVATE KPMP_BUILDING_LIBRARY)
target_compile_options(kpmp PRIVATE -Wall -Wextra)
target_link_libraries(kpmp PRIVATE kpmp_core)
target_include_directories(kpmp PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Exclude the static dependencies' symbols from the dynamic table too.
target_link_options(kpmp PRIVATE -Wl,--exclude-libs,ALL
                                 -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/kpmp.map)
set_target_properties(kpmp PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${KPMP_ABI_VERSION}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kpmp.map)
install(TARGETS kpmp EXPORT kpmpTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/kpmp/kpmp.h ${PROJECT_SOURCE_DIR}/include/kpmp/kpmp.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kpmp)
install(EXPORT kpmpTargets NAMESPACE kpmp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kpmp)
