# The live view (docs/view.md): an HTTP + WebSocket server on Boost.Beast
# (header-only, in Debian's libboost-dev) and the page it serves. three.js
# comes from the npm registry at build time, pinned by web/package-lock.json,
# and is copied into the build tree: nothing is downloaded at run time.
file(GLOB HAPTIC_VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(haptic_view STATIC ${HAPTIC_VIEW_SOURCES})
add_library(haptic::view ALIAS haptic_view)
haptic_use_precompiled_header(TARGET haptic_view FROM haptic_library_pch)
target_include_directories(haptic_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haptic_view PUBLIC haptic::engine PRIVATE pthread)

set(HAPTIC_VIEW_ASSETS_DIR "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/haptic/view" CACHE INTERNAL "")
target_compile_definitions(haptic_view PRIVATE HAPTIC_VIEW_BUILD_ASSETS="${HAPTIC_VIEW_ASSETS_DIR}")

# The page's files and three.js, into the build tree (and the install prefix).
# Off in fuzz trees, which build only the fuzz targets.
option(HAPTIC_VIEW_PAGE "Install three.js with npm and copy the view's page into the build tree" ON)
if(HAPTIC_VIEW_PAGE AND NOT HAPTIC_FUZZ)
  find_program(HAPTIC_NPM npm)
  if(NOT HAPTIC_NPM)
    message(FATAL_ERROR "the view's page needs npm to install three.js from the npm registry "
                        "(Debian: apt-get install nodejs npm), or configure with -DHAPTIC_VIEW_PAGE=OFF")
  endif()
  set(web ${CMAKE_CURRENT_SOURCE_DIR}/web)
  set(npm_dir ${PROJECT_BINARY_DIR}/view-npm)
  set(HAPTIC_VIEW_NODE_MODULES ${npm_dir}/node_modules CACHE INTERNAL "")
  file(MAKE_DIRECTORY ${npm_dir})
  add_custom_command(
    OUTPUT ${npm_dir}/node_modules/.package-lock.json
    COMMAND ${CMAKE_COMMAND} -E copy ${web}/package.json ${web}/package-lock.json ${npm_dir}/
    COMMAND ${HAPTIC_NPM} ci --no-audit --no-fund --loglevel=error
    WORKING_DIRECTORY ${npm_dir}
    DEPENDS ${web}/package.json ${web}/package-lock.json
    COMMENT "npm ci: three.js (and playwright-core for the browser test), pinned by package-lock.json"
    VERBATIM)
  # Only the three.js add-ons the page imports.
  set(three ${npm_dir}/node_modules/three)
  set(addons controls/OrbitControls.js loaders/OBJLoader.js loaders/STLLoader.js
             geometries/ConvexGeometry.js math/ConvexHull.js)
  set(copy_addons)
  foreach(a IN LISTS addons)
    get_filename_component(d ${a} DIRECTORY)
    list(APPEND copy_addons COMMAND ${CMAKE_COMMAND} -E make_directory ${HAPTIC_VIEW_ASSETS_DIR}/three/addons/${d}
                            COMMAND ${CMAKE_COMMAND} -E copy ${three}/examples/jsm/${a}
                                    ${HAPTIC_VIEW_ASSETS_DIR}/three/addons/${a})
  endforeach()
  file(GLOB page CONFIGURE_DEPENDS ${web}/*.html ${web}/*.js ${web}/*.css)
  add_custom_command(
    OUTPUT ${HAPTIC_VIEW_ASSETS_DIR}/.copied
    COMMAND ${CMAKE_COMMAND} -E make_directory ${HAPTIC_VIEW_ASSETS_DIR}/three
    COMMAND ${CMAKE_COMMAND} -E copy ${page} ${HAPTIC_VIEW_ASSETS_DIR}/
    COMMAND ${CMAKE_COMMAND} -E copy ${three}/build/three.module.js ${three}/build/three.core.js
            ${three}/LICENSE ${HAPTIC_VIEW_ASSETS_DIR}/three/
    ${copy_addons}
    COMMAND ${CMAKE_COMMAND} -E touch ${HAPTIC_VIEW_ASSETS_DIR}/.copied
    DEPENDS ${page} ${npm_dir}/node_modules/.package-lock.json
    COMMENT "The view's page and three.js -> ${HAPTIC_VIEW_ASSETS_DIR}"
    VERBATIM)
  add_custom_target(haptic_view_page ALL DEPENDS ${HAPTIC_VIEW_ASSETS_DIR}/.copied)
  add_dependencies(haptic_view haptic_view_page)
  install(DIRECTORY ${HAPTIC_VIEW_ASSETS_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/haptic/view
          PATTERN .copied EXCLUDE)
endif()
