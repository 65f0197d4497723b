# The include half of the layering check (cmake/GoochLayers.cmake): every
# #include line of every C++ file of every layer's folder must name
#   - a header of the layer itself or of a layer it may use, for quoted
#     includes of the project (harness/..., lighting/..., models/...), and
#     none of the headers the layer avoids (gooch_layer AVOIDS), and
#   - for a GL-free layer, no GL, EGL or KHR header (<GL/...>, <EGL/...>,
#     <KHR/...>, <GLES...>), and for an OpenImageIO-free one no
#     <OpenImageIO/...>.
# A link graph cannot see a header-only use (an inline function, a type);
# this can.
#
#   cmake -DROOT=<source dir> -DTABLE=<build dir>/gooch_layers.txt -P check_layer_includes.cmake
#
# TABLE has one line a layer: name|folder|gl_free|oiio_free|folders,it,may,use[|avoided,headers]
# (written by gooch_check_layers at configure time).

cmake_minimum_required(VERSION 3.25)

if(NOT ROOT OR NOT TABLE)
  message(FATAL_ERROR "usage: cmake -DROOT=<dir> -DTABLE=<file> -P check_layer_includes.cmake")
endif()
file(STRINGS ${TABLE} lines)
set(layer_folders "")
foreach(line IN LISTS lines)
  string(REPLACE "|" ";" f "${line}")
  list(GET f 1 folder)
  list(APPEND layer_folders ${folder})
endforeach()

set(errors "")
set(files_checked 0)
foreach(line IN LISTS lines)
  string(REPLACE "|" ";" f "${line}")
  list(LENGTH f n)
  list(GET f 0 layer)
  list(GET f 1 folder)
  list(GET f 2 gl_free)
  list(GET f 3 oiio_free)
  set(reach "")
  if(n GREATER 4)
    list(GET f 4 reach)
    string(REPLACE "," ";" reach "${reach}")
  endif()
  set(avoids "")
  if(n GREATER 5)
    list(GET f 5 avoids)
    string(REPLACE "," ";" avoids "${avoids}")
  endif()
  set(allowed ${folder} ${reach})
  file(GLOB_RECURSE sources RELATIVE ${ROOT} ${ROOT}/${folder}/*.h ${ROOT}/${folder}/*.cpp ${ROOT}/${folder}/*.inc)
  foreach(source IN LISTS sources)
    # A file inside a deeper layer's folder belongs to that layer.
    set(owner "")
    foreach(other IN LISTS layer_folders)
      string(LENGTH "${other}" len)
      string(LENGTH "${owner}" owner_len)
      string(SUBSTRING "${source}" 0 ${len} head)
      if(head STREQUAL other AND len GREATER owner_len)
        set(owner ${other})
      endif()
    endforeach()
    if(NOT owner STREQUAL folder)
      continue()
    endif()
    math(EXPR files_checked "${files_checked} + 1")
    file(STRINGS ${ROOT}/${source} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
    foreach(inc IN LISTS includes)
      if(inc MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\"")
        set(path ${CMAKE_MATCH_1})
        if(NOT path MATCHES "^(harness|lighting|models|tests)/")
          continue()  # a file beside the includer, or generated
        endif()
        set(target_folder "")
        foreach(other IN LISTS layer_folders)
          string(LENGTH "${other}" len)
          string(LENGTH "${target_folder}" target_len)
          string(SUBSTRING "${path}" 0 ${len} head)
          if(head STREQUAL other AND len GREATER target_len)
            set(target_folder ${other})
          endif()
        endforeach()
        if(path IN_LIST avoids)
          list(APPEND errors "${source}: layer ${layer} may not include \"${path}\" (it avoids that header)")
        elseif(target_folder STREQUAL "")
          list(APPEND errors "${source}: #include \"${path}\" is in no layer")
        elseif(NOT target_folder IN_LIST allowed)
          list(APPEND errors "${source}: layer ${layer} may not include \"${path}\" (layer folder ${target_folder})")
        endif()
      elseif(inc MATCHES "^[ \t]*#[ \t]*include[ \t]*<([^>]+)>")
        set(path ${CMAKE_MATCH_1})
        if(gl_free AND path MATCHES "^(GL|EGL|KHR|GLES[0-9]*)/")
          list(APPEND errors "${source}: layer ${layer} is GL-free but includes <${path}>")
        endif()
        if(oiio_free AND path MATCHES "^OpenImageIO/")
          list(APPEND errors "${source}: layer ${layer} is OpenImageIO-free but includes <${path}>")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

if(errors)
  list(JOIN errors "\n  " text)
  message(FATAL_ERROR "layering violated by #include lines:\n  ${text}")
endif()
list(LENGTH lines layers)
message(STATUS "layering: ${files_checked} files of ${layers} layers include only what their layer may use")
