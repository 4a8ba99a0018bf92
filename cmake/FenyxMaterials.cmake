# fenyx_add_materials: compile fenyx material graphs as part of a CMake build.
#
#   fenyx_add_materials(TARGET <target>
#                       GRAPHS <graph.json>...
#                       [SCENE <scene.json>]        # specialize the shaders to this scene's lights
#                       [MAX_LIGHTS <n>]            # dynamic light array size (default 8; not with SCENE)
#                       [NO_OPTIMIZE]               # skip the IR passes and spirv-opt
#                       [CACHE <dir-or-url>]        # fenyx compile --cache: a folder, or an http:// cache
#                                                   # server a build farm shares (docs/embedding.md)
#                       [SHADER_TARGETS <lang>...]  # glsl hlsl glsl410 glsl330 essl300 msl (default glsl hlsl):
#                                                   # `fenyx compile --target`
#                       [ALLOW_PATHS <dir>...]      # folders graphs and the scene may name files in
#                       [LIBRARY_DIRS <dir>...]     # folders imports are looked up in: `fenyx compile -L`
#                       [EMBED]                     # generate C++: SPIR-V arrays, entry points, block structs
#                       [NAMESPACE <ns>]            # of the generated code (default fenyx::materials)
#                       [VARIANTS <name=value>...]  # pin static parameters: `fenyx compile --variant`
#                       [OUTPUT_DIRECTORY <dir>])   # default ${CMAKE_CURRENT_BINARY_DIR}/fenyx/<target>
#
# GRAPHS may list material instances ("kind": "material_instance"): each one's step writes
# NAME.instance/ (its base's files and NAME.instance.json) in the output directory and, with EMBED,
# NAME.h / NAME.cpp holding the instance's material block bytes (ns::NAME::materialBlock); list the
# base too for the base's own header (its SPIR-V and block structs).
#
# GRAPHS may list materials with static parameters ("static": true): each one's step compiles every
# variant (or those VARIANTS pins) and declares NAME.variants.json, written last, as its output (the
# index lists the variants' files); with EMBED, NAME.h / NAME.cpp hold each variant's constants in
# ns::NAME::<values> and the table ns::NAME::variants with findVariant(key) (docs/embedding.md).
#
# For each graph, one build step runs `fenyx compile` into the output directory (NAME.vert.glsl,
# NAME.frag.glsl, NAME.vs.hlsl, NAME.ps.hlsl, four NAME.*.spv and NAME.layout.json, NAME being the
# graph's "name" or its file stem; the geometry, tessellation or compute stages' files too where the
# graph has them, see docs/formats.md; EMBED accepts vertex + fragment materials only) and, with EMBED, `fenyx-embed` writes NAME.h and NAME.cpp there;
# the .cpp files are added to <target>'s sources, the output directory to its include path, so
#   #include "NAME.h"
# works. The step depends on the graph, the scene, every node definition file the graph imports and
# every texture it names (read from the depfile `fenyx compile --depfile` writes) and the tools, so
# editing one graph, library file or texture reruns the steps of the materials that read it only,
# and a build with nothing changed runs nothing. SHADER_TARGETS glsl (or hlsl) writes that
# language's sources and SPIR-V only (the layout lists those; EMBED embeds those only); glsl410, glsl330 and
# essl300 add NAME.TARGET.vert.glsl... (OpenGL sources, no SPIR-V; EMBED needs glsl or hlsl beside them); msl adds the
# Metal sources NAME.vert.metal and NAME.frag.metal (NAME.comp.metal for a post-process), which
# EMBED does not embed; a graph with a geometry or tessellation stage fails its step with msl. Generated C++ is rewritten only when
# its contents change, so touching a graph recompiles no C++.
#
# Every path a document names (a graph's texture defaults; the scene's material, mesh, textures,
# post) must stay inside that document's folder tree, symlinks resolved; ALLOW_PATHS passes each
# folder (relative ones against CMAKE_CURRENT_SOURCE_DIR) to `fenyx compile --allow-path`.
# LIBRARY_DIRS passes each folder (relative ones likewise) to `fenyx compile -L`, in order: where an
# import that is not beside the graph is looked up (docs/formats.md, "Node definitions and imports").
#
# After the call, <target> has the properties FENYX_MATERIAL_DIRECTORY (the output directory) and
# FENYX_MATERIALS (the material names), and <target>_FENYX_MATERIAL_DIRECTORY is set in the caller.
#
# Requires CMake 3.20 (DEPFILE with the Makefile generators) and a single-configuration or Ninja
# Multi-Config generator. The tools are the imported targets fenyx::fenyx and fenyx::embed (inside
# fenyx's own build: FENYX_COMPILER_TOOL, FENYX_EMBED_TOOL and FENYX_HEADERS_TARGET name others).

cmake_policy(PUSH)
cmake_policy(VERSION 3.20...3.28)

# The file suffixes of the stages `fenyx compile` writes for a graph (sources and SPIR-V).
function(_fenyx_material_stages graph out_var)
  file(READ "${graph}" _text)
  string(JSON _kind ERROR_VARIABLE _error GET "${_text}" kind)
  if(NOT _error AND _kind STREQUAL "post_process")
    set(${out_var} comp.glsl cs.hlsl glsl.comp.spv hlsl.comp.spv comp.metal PARENT_SCOPE)
    return()
  endif()
  set(_stages vert.glsl frag.glsl vs.hlsl ps.hlsl glsl.vert.spv glsl.frag.spv hlsl.vert.spv hlsl.frag.spv
      vert.metal frag.metal)
  string(JSON _tessellation ERROR_VARIABLE _error GET "${_text}" tessellation)
  if(NOT _error)
    list(APPEND _stages tesc.glsl hs.hlsl tese.glsl ds.hlsl glsl.tesc.spv hlsl.tesc.spv glsl.tese.spv
         hlsl.tese.spv)
  endif()
  string(JSON _sprites ERROR_VARIABLE _no_sprites GET "${_text}" sprites)
  if(NOT _no_sprites OR _text MATCHES "\"op\"[ \t\r\n]*:[ \t\r\n]*\"(face_normal|barycentric)\"")
    list(APPEND _stages geom.glsl gs.hlsl glsl.geom.spv hlsl.geom.spv)
  endif()
  set(${out_var} ${_stages} PARENT_SCOPE)
endfunction()

# Whether a graph has a parameter with "static": true (its variants: docs/formats.md, "Static
# switches and variants"). The text is searched first, so that only such graphs' nodes are walked.
function(_fenyx_has_static_parameters graph out_var)
  set(${out_var} FALSE PARENT_SCOPE)
  file(READ "${graph}" _text)
  if(NOT _text MATCHES "\"static\"[ \t\r\n]*:[ \t\r\n]*true")
    return()
  endif()
  string(JSON _count ERROR_VARIABLE _error LENGTH "${_text}" nodes)
  if(_error OR _count EQUAL 0)
    return()
  endif()
  math(EXPR _last "${_count} - 1")
  foreach(_i RANGE ${_last})
    string(JSON _id MEMBER "${_text}" nodes ${_i})
    string(JSON _static ERROR_VARIABLE _error GET "${_text}" nodes "${_id}" static)
    if(NOT _error AND _static)
      set(${out_var} TRUE PARENT_SCOPE)
      return()
    endif()
  endforeach()
endfunction()

# The name `fenyx compile` gives a graph's outputs: its "name", else its stem made an identifier.
function(_fenyx_material_name graph out_var)
  file(READ "${graph}" _text)
  string(JSON _name ERROR_VARIABLE _error GET "${_text}" name)
  if(_error OR NOT _name MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    get_filename_component(_name "${graph}" NAME)
    string(REGEX REPLACE "\\.[^.]*$" "" _name "${_name}")  # the stem: up to the last dot
    string(MAKE_C_IDENTIFIER "${_name}" _name)
    if(_name STREQUAL "" OR _name MATCHES "^[0-9]")
      set(_name "_${_name}")
    endif()
  endif()
  set(${out_var} "${_name}" PARENT_SCOPE)
endfunction()

function(fenyx_add_materials)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "EMBED;NO_OPTIMIZE" "TARGET;SCENE;MAX_LIGHTS;NAMESPACE;OUTPUT_DIRECTORY;CACHE"
                        "GRAPHS;ALLOW_PATHS;LIBRARY_DIRS;SHADER_TARGETS;VARIANTS")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "fenyx_add_materials: unknown arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_TARGET)
    message(FATAL_ERROR "fenyx_add_materials: TARGET is required")
  endif()
  if(NOT TARGET "${ARG_TARGET}")
    message(FATAL_ERROR "fenyx_add_materials: '${ARG_TARGET}' is not a target (create it first)")
  endif()
  if(NOT ARG_GRAPHS)
    message(FATAL_ERROR "fenyx_add_materials: GRAPHS needs at least one graph")
  endif()
  if(ARG_SCENE AND DEFINED ARG_MAX_LIGHTS)
    message(FATAL_ERROR "fenyx_add_materials: SCENE and MAX_LIGHTS exclude each other")
  endif()
  if(DEFINED ARG_MAX_LIGHTS AND NOT ARG_MAX_LIGHTS MATCHES "^[1-9][0-9]*$")
    message(FATAL_ERROR "fenyx_add_materials: MAX_LIGHTS must be a positive integer")
  endif()

  set(_shader_targets glsl hlsl)
  if(DEFINED ARG_SHADER_TARGETS OR "SHADER_TARGETS" IN_LIST ARG_KEYWORDS_MISSING_VALUES)
    set(_shader_targets ${ARG_SHADER_TARGETS})
    if(NOT _shader_targets)
      message(FATAL_ERROR "fenyx_add_materials: SHADER_TARGETS needs one or more of glsl, hlsl, glsl410, glsl330, essl300, msl")
    endif()
    set(_seen)
    foreach(_t IN LISTS _shader_targets)
      if(NOT _t MATCHES "^(glsl|hlsl|glsl410|glsl330|essl300|msl)$")
        message(FATAL_ERROR "fenyx_add_materials: unknown SHADER_TARGETS '${_t}' (glsl, hlsl, glsl410, glsl330, essl300, msl)")
      endif()
      if(_t IN_LIST _seen)
        message(FATAL_ERROR "fenyx_add_materials: SHADER_TARGETS names '${_t}' twice")
      endif()
      list(APPEND _seen "${_t}")
    endforeach()
    if(ARG_EMBED AND NOT "glsl" IN_LIST _shader_targets AND NOT "hlsl" IN_LIST _shader_targets)
      message(FATAL_ERROR "fenyx_add_materials: EMBED embeds SPIR-V: SHADER_TARGETS needs glsl or hlsl with it")
    endif()
  endif()

  set(_compiler_tool fenyx::fenyx)
  set(_embed_tool fenyx::embed)
  set(_headers_target fenyx::headers)
  if(FENYX_COMPILER_TOOL)
    set(_compiler_tool "${FENYX_COMPILER_TOOL}")
  endif()
  if(FENYX_EMBED_TOOL)
    set(_embed_tool "${FENYX_EMBED_TOOL}")
  endif()
  if(FENYX_HEADERS_TARGET)
    set(_headers_target "${FENYX_HEADERS_TARGET}")
  endif()
  set(_namespace "fenyx::materials")
  if(ARG_NAMESPACE)
    set(_namespace "${ARG_NAMESPACE}")
  endif()

  set(_out "${CMAKE_CURRENT_BINARY_DIR}/fenyx/${ARG_TARGET}")
  if(ARG_OUTPUT_DIRECTORY)
    get_filename_component(_out "${ARG_OUTPUT_DIRECTORY}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  file(MAKE_DIRECTORY "${_out}")

  set(_options)
  set(_scene_args)
  set(_scene_deps)
  if(ARG_SCENE)
    get_filename_component(_scene "${ARG_SCENE}" ABSOLUTE)
    if(NOT EXISTS "${_scene}")
      message(FATAL_ERROR "fenyx_add_materials: scene '${ARG_SCENE}' does not exist")
    endif()
    list(APPEND _options --scene "${_scene}")
    set(_scene_args --scene "${_scene}")
    set(_scene_deps "${_scene}")
  endif()
  if(DEFINED ARG_MAX_LIGHTS)
    list(APPEND _options --max-lights "${ARG_MAX_LIGHTS}")
  endif()
  foreach(_allowed IN LISTS ARG_ALLOW_PATHS)
    get_filename_component(_allowed "${_allowed}" ABSOLUTE)
    list(APPEND _options --allow-path "${_allowed}")
  endforeach()
  foreach(_library IN LISTS ARG_LIBRARY_DIRS)
    get_filename_component(_library "${_library}" ABSOLUTE)
    if(NOT IS_DIRECTORY "${_library}")
      message(FATAL_ERROR "fenyx_add_materials: LIBRARY_DIRS '${_library}' is not a folder")
    endif()
    list(APPEND _options -L "${_library}")
  endforeach()
  if(ARG_NO_OPTIMIZE)
    list(APPEND _options --no-optimize)
  endif()
  if(ARG_CACHE)
    # A content-addressed cache is no input of the step: a hit gives the bytes a compile would.
    set(_cache "${ARG_CACHE}")
    if(NOT _cache MATCHES "^https?://")
      get_filename_component(_cache "${_cache}" ABSOLUTE BASE_DIR "${CMAKE_BINARY_DIR}")
    endif()
    list(APPEND _options --cache "${_cache}")
  endif()
  set(_variant_options)
  foreach(_pin IN LISTS ARG_VARIANTS)
    if(NOT _pin MATCHES "^[A-Za-z_][A-Za-z0-9_]*=[A-Za-z_][A-Za-z0-9_]*$")
      message(FATAL_ERROR "fenyx_add_materials: VARIANTS '${_pin}' is not NAME=VALUE")
    endif()
    list(APPEND _variant_options --variant "${_pin}")
  endforeach()
  list(JOIN _shader_targets "," _target_list)
  list(APPEND _options --target "${_target_list}")

  get_target_property(_names "${ARG_TARGET}" FENYX_MATERIALS)
  if(NOT _names)
    set(_names)
  endif()
  set(_sources)
  foreach(_graph_arg IN LISTS ARG_GRAPHS)
    get_filename_component(_graph "${_graph_arg}" ABSOLUTE)
    if(NOT EXISTS "${_graph}")
      message(FATAL_ERROR "fenyx_add_materials: graph '${_graph_arg}' does not exist")
    endif()
    _fenyx_material_name("${_graph}" _name)
    _fenyx_has_static_parameters("${_graph}" _has_variants)
    # Two steps must not write the same files: one name per output directory, across all calls.
    get_property(_claimed GLOBAL PROPERTY _FENYX_MATERIAL_OUTPUTS)
    if("${_out}/${_name}" IN_LIST _claimed)
      message(FATAL_ERROR "fenyx_add_materials: a material named '${_name}' is already compiled into ${_out} "
                          "(give this call another OUTPUT_DIRECTORY)")
    endif()
    set_property(GLOBAL APPEND PROPERTY _FENYX_MATERIAL_OUTPUTS "${_out}/${_name}")
    list(APPEND _names "${_name}")

    set(_base "${_out}/${_name}")
    file(READ "${_graph}" _document)
    string(JSON _document_kind ERROR_VARIABLE _no_kind GET "${_document}" kind)
    if(NOT _no_kind AND _document_kind STREQUAL "material_instance")
      # A material instance (docs/formats.md, "Material instances"): its step compiles the base into a
      # folder of its own, NAME.instance/ (the base's files and NAME.instance.json, whose "layout" is
      # beside it), so it never writes the files of a base that GRAPHS lists too; with EMBED,
      # fenyx-embed --instance writes NAME.h with the material block's bytes. The depfile lists the
      # instance, the base, the base's imports and the textures.
      set(_instance_dir "${_base}.instance")
      set(_outputs "${_instance_dir}/${_name}.instance.json")
      set(_embed_command)
      if(ARG_EMBED)
        list(APPEND _outputs "${_base}.h" "${_base}.cpp")
        set(_embed_command COMMAND "${_embed_tool}" --instance "${_instance_dir}/${_name}.instance.json"
            --header "${_base}.h" --source "${_base}.cpp" --namespace "${_namespace}")
      endif()
      set(_compile_dir "${_instance_dir}")
      set(_compile_extra)
      set(_comment "material instance ${_name} (${_graph_arg})")
    else()
      # The stages `fenyx compile` writes files for (docs/formats.md): a post-process graph has a
      # compute stage only; a material vertex and fragment, tessellation control and evaluation with
      # "tessellation", a geometry stage where a node is face_normal or barycentric.
      _fenyx_material_stages("${_graph}" _stages)
      list(LENGTH _stages _stage_count)
      set(_outputs "${_base}.layout.json")
      foreach(_stage IN LISTS _stages)
        # A language's files: NAME.*.glsl and NAME.glsl.*.spv (hlsl alike); msl's NAME.*.metal.
        string(REGEX MATCH "(^glsl[.]|[.]glsl$)" _is_glsl "${_stage}")
        if(_is_glsl)
          set(_language glsl)
        elseif(_stage MATCHES "[.]metal$")
          set(_language msl)
        else()
          set(_language hlsl)
        endif()
        if(_language IN_LIST _shader_targets)
          list(APPEND _outputs "${_base}.${_stage}")
        endif()
        # The OpenGL dialects' sources: NAME.glsl410.vert.glsl beside NAME.vert.glsl (no SPIR-V).
        if(_stage MATCHES "^[a-z]+[.]glsl$")
          foreach(_gl IN ITEMS glsl410 glsl330 essl300)
            if(_gl IN_LIST _shader_targets)
              list(APPEND _outputs "${_base}.${_gl}.${_stage}")
            endif()
          endforeach()
        endif()
      endforeach()
      if(ARG_EMBED AND NOT _stage_count EQUAL 10)  # counted over the three languages
        message(FATAL_ERROR "fenyx_add_materials: EMBED cannot embed '${_graph_arg}' yet: it has stages other "
                            "than vertex and fragment (bind the .spv files its layout lists)")
      endif()
      if(_has_variants)
        # Static parameters (docs/formats.md, "Static switches and variants"): the step writes every
        # variant's files and, last, NAME.variants.json, its one declared output (the depfile's target;
        # which files the variants share is known only once they are compiled, so the index lists
        # them). `fenyx compile` builds the variants in parallel (-j: one thread per CPU); with EMBED,
        # fenyx-embed --variants writes NAME.h with one namespace per variant and findVariant(key).
        set(_outputs "${_base}.variants.json")
        set(_embed_command)
        if(ARG_EMBED)
          list(APPEND _outputs "${_base}.h" "${_base}.cpp")
          set(_embed_command COMMAND "${_embed_tool}" --variants "${_base}.variants.json" --graph "${_graph}"
              --header "${_base}.h" --source "${_base}.cpp" --namespace "${_namespace}")
        endif()
        set(_compile_extra ${_variant_options})
        set(_comment "material ${_name} (${_graph_arg}, every variant)")
      else()
        set(_embed_args)
        if(ARG_EMBED)
          list(APPEND _outputs "${_base}.h" "${_base}.cpp")
          set(_embed_args --header "${_base}.h" --source "${_base}.cpp" --namespace "${_namespace}")
        endif()
        set(_embed_command COMMAND "${_embed_tool}" --layout "${_base}.layout.json" --graph "${_graph}"
            ${_scene_args} ${_embed_args})
        set(_compile_extra)
        set(_comment "material ${_name} (${_graph_arg})")
      endif()
      set(_compile_dir "${_out}")
    endif()
    # The one step of every kind: the depfile (fenyx compile --depfile) names the graph, the scene,
    # the node definition files the graph imports and its textures, so editing one reruns it; the
    # graph's name is checked first, since the outputs carry it.
    set(_depfile "${_out}/${_name}.d")
    add_custom_command(
      OUTPUT ${_outputs}
      COMMAND "${_embed_tool}" --check-name "${_name}" --graph "${_graph}"
      COMMAND "${_compiler_tool}" compile "${_graph}" -o "${_compile_dir}" ${_options} ${_compile_extra}
              --depfile "${_depfile}"
      ${_embed_command}
      DEPENDS "${_graph}" ${_scene_deps} "${_compiler_tool}" "${_embed_tool}"
      DEPFILE "${_depfile}"
      COMMENT "fenyx: compiling ${_comment}"
      VERBATIM)
    list(APPEND _sources ${_outputs})
  endforeach()

  target_sources("${ARG_TARGET}" PRIVATE ${_sources})
  if(ARG_EMBED)
    target_include_directories("${ARG_TARGET}" PRIVATE "${_out}")
    target_link_libraries("${ARG_TARGET}" PRIVATE "${_headers_target}")
  endif()
  set_target_properties("${ARG_TARGET}" PROPERTIES FENYX_MATERIAL_DIRECTORY "${_out}" FENYX_MATERIALS "${_names}")
  set(${ARG_TARGET}_FENYX_MATERIAL_DIRECTORY "${_out}" PARENT_SCOPE)
endfunction()

cmake_policy(POP)
