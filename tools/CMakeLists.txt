# The language server's code (tools/zebc/lsp_*.cpp), a library of its own:
# `zebc lsp` (cmd_lsp.cpp) and bench/lsp_bench drive it.
file(GLOB lsp_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/zebc/lsp_*.cpp)
add_library(zebc_lsp STATIC ${lsp_srcs})
target_compile_options(zebc_lsp PRIVATE ${ZEBC_WARNINGS})
target_link_libraries(zebc_lsp PUBLIC zebc_backend)

# The zebc driver: one file per subcommand under tools/zebc/.
file(GLOB_RECURSE zebc_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/zebc/*.cpp)
list(REMOVE_ITEM zebc_srcs ${lsp_srcs})
add_executable(zebc ${zebc_srcs})
target_compile_options(zebc PRIVATE ${ZEBC_WARNINGS})
target_link_libraries(zebc PRIVATE zebc_lsp zebc_backend PkgConfig::HTTPLIB)
target_compile_definitions(zebc PRIVATE ZEBC_SOURCE_STDLIB="${PROJECT_SOURCE_DIR}/stdlib"
                                        ZEBC_SOURCE_VIEWER="${PROJECT_SOURCE_DIR}/tools/viewer")
# The stdlib is found beside the binary unless --stdlib or ZEBC_STDLIB says otherwise.
add_custom_command(TARGET zebc POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink ${PROJECT_SOURCE_DIR}/stdlib $<TARGET_FILE_DIR:zebc>/stdlib
  COMMAND ${CMAKE_COMMAND} -E create_symlink ${PROJECT_SOURCE_DIR}/tools/viewer $<TARGET_FILE_DIR:zebc>/viewer)
install(TARGETS zebc RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/stdlib/ DESTINATION bin/stdlib)
# The viewer's page and the two files of three.js it inlines (zebc view).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/viewer/page/ DESTINATION bin/viewer/page)
install(FILES ${PROJECT_SOURCE_DIR}/tools/viewer/node_modules/three/build/three.module.min.js
        DESTINATION bin/viewer/node_modules/three/build OPTIONAL)
install(FILES ${PROJECT_SOURCE_DIR}/tools/viewer/node_modules/three/examples/jsm/controls/OrbitControls.js
        DESTINATION bin/viewer/node_modules/three/examples/jsm/controls OPTIONAL)
