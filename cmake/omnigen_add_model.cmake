# omnigen_add_model(<target> SPEC <spec.yaml> [FORMALISM quasi|chaplygin|pseudoinverse|pseudoinverse_nh]
#                   [FOLD <param>...] [INDEPENDENT <wheel>...] [NAME <model name>])
#
# Makes <target> an INTERFACE library whose include directory holds <model name>.hpp, derived from the spec by
# `omnigen derive` at build time, again whenever the spec or the omnigen program changes. The model name is the
# spec's top-level `name:` (read at configure time; editing the spec re-runs the configure step) unless NAME is
# given. FOLD all folds every parameter. The header is self-contained C++17 (no Eigen, no runtime needed).
function(omnigen_add_model target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SPEC;FORMALISM;NAME" "FOLD;INDEPENDENT")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "omnigen_add_model(${target}): unknown arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_SPEC)
    message(FATAL_ERROR "omnigen_add_model(${target}): SPEC <spec.yaml> is required")
  endif()
  if(NOT TARGET omnigen::omnigen)
    message(FATAL_ERROR "omnigen_add_model(${target}): the target omnigen::omnigen is missing (find_package(omnigen))")
  endif()
  get_filename_component(spec "${arg_SPEC}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${spec}")
    message(FATAL_ERROR "omnigen_add_model(${target}): spec '${spec}' does not exist")
  endif()
  set(formalism quasi)
  if(arg_FORMALISM)
    set(formalism ${arg_FORMALISM})
  endif()
  if(NOT formalism MATCHES "^(quasi|chaplygin|pseudoinverse|pseudoinverse_nh)$")
    message(FATAL_ERROR "omnigen_add_model(${target}): FORMALISM expects quasi, chaplygin, pseudoinverse or "
                        "pseudoinverse_nh, got '${formalism}'")
  endif()

  set(name "${arg_NAME}")
  if(NOT name)
    # The header's file name comes from the spec's top-level `name:`; re-read it when the spec changes.
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${spec}")
    file(STRINGS "${spec}" name_line REGEX "^name:")
    if(name_line MATCHES "^name:[ \t]*[\"']?([A-Za-z_][A-Za-z0-9_]*)")
      set(name "${CMAKE_MATCH_1}")
    else()
      message(FATAL_ERROR "omnigen_add_model(${target}): no top-level 'name: <identifier>' in '${spec}' (or pass NAME)")
    endif()
  endif()

  set(dir "${CMAKE_CURRENT_BINARY_DIR}/omnigen_models/${target}")
  set(header "${dir}/${name}.hpp")
  set(cmd derive "${spec}" -o "${dir}")
  if(arg_NAME)
    list(APPEND cmd --name "${name}")
  endif()
  if(NOT formalism STREQUAL "quasi")
    list(APPEND cmd --formalism ${formalism})
  endif()
  if(arg_FOLD)
    list(JOIN arg_FOLD "," fold)
    list(APPEND cmd --fold "${fold}")
  endif()
  if(arg_INDEPENDENT)
    list(JOIN arg_INDEPENDENT "," independent)
    list(APPEND cmd --independent "${independent}")
  endif()
  add_custom_command(OUTPUT "${header}"
    COMMAND omnigen::omnigen ${cmd}
    DEPENDS "${spec}" "$<TARGET_FILE:omnigen::omnigen>"
    COMMENT "omnigen: deriving ${name}.hpp from ${arg_SPEC} (${formalism})"
    VERBATIM)
  add_custom_target(${target}_omnigen_header DEPENDS "${header}")
  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE "${dir}")
  target_compile_features(${target} INTERFACE cxx_std_17)
  add_dependencies(${target} ${target}_omnigen_header)
  set_target_properties(${target} PROPERTIES OMNIGEN_MODEL_NAME "${name}" OMNIGEN_MODEL_HEADER "${header}")
endfunction()
