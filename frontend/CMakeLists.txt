# Source manager, diagnostics, parser (ANTLR kept private), AST, semantic analysis.
# pugixml reads SiGML (frontend/sigml); Debian's libpugixml-dev.
find_package(pugixml REQUIRED)
zebc_stage(zebc_frontend frontend fmt::fmt nlohmann_json::nlohmann_json pugixml::pugixml)
get_target_property(zebc_frontend_type zebc_frontend TYPE)
if(NOT zebc_frontend_type STREQUAL "INTERFACE_LIBRARY")
  target_link_libraries(zebc_frontend PRIVATE zebc_grammar)
endif()
