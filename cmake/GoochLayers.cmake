# The layers of gooch and the rule between them, enforced twice:
#
#   gooch_layer(<name> <folder> [TARGET <target>] [GL_FREE] [OIIO_FREE] [USES <layer>...]
#               [AVOIDS <header>...])
#     declares a layer: its folder, its library (gooch_<name> unless TARGET
#     says otherwise) and the layers it may use. A layer may use what its
#     USES name and, through them, what they use (PUBLIC links propagate).
#     GL_FREE: nothing of GL or EGL may reach it (no gooch_gl, no libEGL, no
#     GL/EGL headers); OIIO_FREE: nothing of OpenImageIO either. AVOIDS:
#     headers of a layer it uses that it may still not include (compare uses
#     core's threads but not its exit codes or case status).
#
#   gooch_forbid(<target> [GL] [OIIO])
#     the same restriction for a target outside the table (a test binary).
#
#   gooch_check_layers()
#     called once every target exists: walks each layer's and each forbidding
#     target's link graph (LINK_LIBRARIES, INTERFACE_LINK_LIBRARIES, through
#     $<LINK_ONLY:...>) and stops the configure with FATAL_ERROR when a layer
#     links a gooch library it may not use, or a GL-free target reaches GL (or
#     an OpenImageIO-free one reaches OpenImageIO). It also writes the table
#     for the include scan (cmake/check_layer_includes.cmake, CTest test
#     layering.includes), which checks every #include line of every layer's
#     files against the same rule: a link graph cannot see a header-only use.

# Targets that are GL or EGL, and targets that are OpenImageIO. Matched as
# regular expressions against every name in a link graph.
set(GOOCH_GL_LINK_PATTERNS "^gooch_gl$" "^gooch_render$" "^OpenGL::" "^(lib)?(EGL|GL|OpenGL|GLX|OSMesa)$")
set(GOOCH_OIIO_LINK_PATTERNS "^gooch_oiio$" "^gooch_image_io$" "OpenImageIO" "^(lib)?OpenImageIO")

define_property(GLOBAL PROPERTY GOOCH_LAYERS BRIEF_DOCS "gooch layers in declaration order" FULL_DOCS "gooch_layer")
define_property(GLOBAL PROPERTY GOOCH_FORBIDDING BRIEF_DOCS "targets with gooch_forbid" FULL_DOCS "gooch_forbid")

function(gooch_layer name folder)
  cmake_parse_arguments(L "GL_FREE;OIIO_FREE" "TARGET" "USES;AVOIDS" ${ARGN})
  if(NOT L_TARGET)
    set(L_TARGET gooch_${name})
  endif()
  get_property(layers GLOBAL PROPERTY GOOCH_LAYERS)
  foreach(used IN LISTS L_USES)
    if(NOT used IN_LIST layers)
      message(FATAL_ERROR "gooch_layer(${name}): uses '${used}', which is not declared before it")
    endif()
  endforeach()
  # Everything the layer may reach: its USES and what they may reach.
  set(reach ${L_USES})
  foreach(used IN LISTS L_USES)
    get_property(r GLOBAL PROPERTY GOOCH_LAYER_${used}_REACH)
    list(APPEND reach ${r})
  endforeach()
  list(REMOVE_DUPLICATES reach)
  set_property(GLOBAL APPEND PROPERTY GOOCH_LAYERS ${name})
  set_property(GLOBAL PROPERTY GOOCH_LAYER_${name}_FOLDER ${folder})
  set_property(GLOBAL PROPERTY GOOCH_LAYER_${name}_TARGET ${L_TARGET})
  set_property(GLOBAL PROPERTY GOOCH_LAYER_${name}_REACH "${reach}")
  set_property(GLOBAL PROPERTY GOOCH_LAYER_${name}_GL_FREE ${L_GL_FREE})
  set_property(GLOBAL PROPERTY GOOCH_LAYER_${name}_OIIO_FREE ${L_OIIO_FREE})
  set_property(GLOBAL PROPERTY GOOCH_LAYER_${name}_AVOIDS "${L_AVOIDS}")
endfunction()

function(gooch_forbid target)
  cmake_parse_arguments(F "GL;OIIO" "" "" ${ARGN})
  set_property(GLOBAL APPEND PROPERTY GOOCH_FORBIDDING ${target})
  set_property(GLOBAL PROPERTY GOOCH_FORBID_${target}_GL ${F_GL})
  set_property(GLOBAL PROPERTY GOOCH_FORBID_${target}_OIIO ${F_OIIO})
endfunction()

# The name a link item stands for: $<LINK_ONLY:x> is x, a directory-scoped
# item "x::@(dir)" is x; other generator expressions are kept as they are
# (and so still match a pattern by name).
function(_gooch_link_item_name item out)
  string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
  string(REGEX REPLACE "::@\\(.*\\)$" "" item "${item}")
  set(${out} "${item}" PARENT_SCOPE)
endfunction()

# Every name in the link graph of `target` (not including itself), each with
# the chain that reaches it, as "name|a -> b -> name".
function(_gooch_link_closure target out)
  set(seen "")
  set(result "")
  set(queue "${target}|${target}")
  while(queue)
    list(POP_FRONT queue entry)
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 current)
    list(GET parts 1 chain)
    if(NOT TARGET ${current})
      continue()
    endif()
    get_target_property(type ${current} TYPE)
    set(items "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(direct ${current} LINK_LIBRARIES)
      if(direct)
        list(APPEND items ${direct})
      endif()
    endif()
    get_target_property(interface ${current} INTERFACE_LINK_LIBRARIES)
    if(interface)
      list(APPEND items ${interface})
    endif()
    foreach(item IN LISTS items)
      _gooch_link_item_name("${item}" name)
      if(name STREQUAL "" OR name IN_LIST seen)
        continue()
      endif()
      list(APPEND seen "${name}")
      list(APPEND result "${name}|${chain} -> ${name}")
      list(APPEND queue "${name}|${chain} -> ${name}")
    endforeach()
  endwhile()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# Appends to `errors` a line for each name of the closure matching a pattern.
function(_gooch_check_forbidden target closure what patterns out_var)
  set(found ${${out_var}})
  foreach(entry IN LISTS closure)
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 name)
    list(GET parts 1 chain)
    foreach(pattern IN LISTS patterns)
      if(name MATCHES "${pattern}")
        list(APPEND found "${target} must be free of ${what} but links ${name}: ${chain}")
        break()
      endif()
    endforeach()
  endforeach()
  set(${out_var} "${found}" PARENT_SCOPE)
endfunction()

function(gooch_check_layers)
  get_property(layers GLOBAL PROPERTY GOOCH_LAYERS)
  set(gooch_targets "")
  foreach(layer IN LISTS layers)
    get_property(t GLOBAL PROPERTY GOOCH_LAYER_${layer}_TARGET)
    list(APPEND gooch_targets ${t})
  endforeach()
  set(errors "")
  set(table "")
  foreach(layer IN LISTS layers)
    get_property(target GLOBAL PROPERTY GOOCH_LAYER_${layer}_TARGET)
    get_property(folder GLOBAL PROPERTY GOOCH_LAYER_${layer}_FOLDER)
    get_property(reach GLOBAL PROPERTY GOOCH_LAYER_${layer}_REACH)
    get_property(gl_free GLOBAL PROPERTY GOOCH_LAYER_${layer}_GL_FREE)
    get_property(oiio_free GLOBAL PROPERTY GOOCH_LAYER_${layer}_OIIO_FREE)
    get_property(avoids GLOBAL PROPERTY GOOCH_LAYER_${layer}_AVOIDS)
    if(NOT TARGET ${target})
      list(APPEND errors "layer ${layer}: its target ${target} does not exist")
      continue()
    endif()
    set(allowed ${target})
    set(reach_folders "")
    foreach(r IN LISTS reach)
      get_property(t GLOBAL PROPERTY GOOCH_LAYER_${r}_TARGET)
      get_property(f GLOBAL PROPERTY GOOCH_LAYER_${r}_FOLDER)
      list(APPEND allowed ${t})
      list(APPEND reach_folders ${f})
    endforeach()
    _gooch_link_closure(${target} closure)
    foreach(entry IN LISTS closure)
      string(REPLACE "|" ";" parts "${entry}")
      list(GET parts 0 name)
      list(GET parts 1 chain)
      if(name IN_LIST gooch_targets AND NOT name IN_LIST allowed)
        list(APPEND errors "layer ${layer} (${target}) may use only [${reach}] but links ${name}: ${chain}")
      endif()
    endforeach()
    if(gl_free)
      _gooch_check_forbidden(${target} "${closure}" "GL" "${GOOCH_GL_LINK_PATTERNS}" errors)
    endif()
    if(oiio_free)
      _gooch_check_forbidden(${target} "${closure}" "OpenImageIO" "${GOOCH_OIIO_LINK_PATTERNS}" errors)
    endif()
    # One line a layer for the include scan: name|folder|gl_free|oiio_free|reach folders|avoided headers
    string(REPLACE ";" "," reach_folders "${reach_folders}")
    string(REPLACE ";" "," avoids "${avoids}")
    list(APPEND table "${layer}|${folder}|${gl_free}|${oiio_free}|${reach_folders}|${avoids}")
  endforeach()
  get_property(forbidding GLOBAL PROPERTY GOOCH_FORBIDDING)
  foreach(target IN LISTS forbidding)
    if(NOT TARGET ${target})
      continue()  # a test binary of an optional part of the build
    endif()
    get_property(no_gl GLOBAL PROPERTY GOOCH_FORBID_${target}_GL)
    get_property(no_oiio GLOBAL PROPERTY GOOCH_FORBID_${target}_OIIO)
    _gooch_link_closure(${target} closure)
    if(no_gl)
      _gooch_check_forbidden(${target} "${closure}" "GL" "${GOOCH_GL_LINK_PATTERNS}" errors)
    endif()
    if(no_oiio)
      _gooch_check_forbidden(${target} "${closure}" "OpenImageIO" "${GOOCH_OIIO_LINK_PATTERNS}" errors)
    endif()
  endforeach()
  if(errors)
    list(JOIN errors "\n  " text)
    message(FATAL_ERROR "gooch layering violated (cmake/GoochLayers.cmake):\n  ${text}")
  endif()
  list(JOIN table "\n" text)
  file(WRITE ${PROJECT_BINARY_DIR}/gooch_layers.txt "${text}\n")
endfunction()
