# Writes the C++ source of pogo_schemas: for every top-level struct of the IDL files, its fully scoped name,
# one self-contained IDL text (the MCAP "omgidl" Schema data) and whether it has a @key member.
#
#   cmake -DIDL_DIR=DIR -DIDL_NAMES=A,B,... -DOUTPUT=FILE.cpp -P generate_schemas.cmake
#
# Self-contained: every #include "X.idl" is replaced by X.idl's text, recursively, each file at most once
# per schema (what the include guards make the C preprocessor do); then every preprocessor line (#include,
# #ifndef/#define/#endif guards, #pragma) is removed, because the IDL readers of Foxglove and Lichtblick
# (@foxglove/omgidl-parser) reject them. Comments stay: they carry the units.
#
# Top-level struct = a struct no struct of these files uses as a member or base type, or a keyed one (Vector3,
# Provenance are parts; MocapPose is a topic type, also when MocapFrame holds a sequence of them). tests check that these are exactly the types of the topic table.
# The struct analysis is a token walk, not a full IDL parser: a use is recognised by the struct's simple
# name, so two structs of one simple name in different modules are refused.
cmake_minimum_required(VERSION 3.25)

foreach(var IDL_DIR IDL_NAMES OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "generate_schemas: -D${var}=... is required")
  endif()
endforeach()
string(REPLACE "," ";" idl_names "${IDL_NAMES}")

# The IDL text of `path` with its includes inlined (files already in POGO_IDL_SEEN are skipped) and every
# preprocessor line removed.
function(pogo_idl_inline path out_var)
  get_property(seen GLOBAL PROPERTY POGO_IDL_SEEN)
  if(path IN_LIST seen)
    set(${out_var} "" PARENT_SCOPE)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY POGO_IDL_SEEN "${path}")
  file(READ "${path}" text)
  string(REPLACE "\r\n" "\n" text "${text}")
  get_filename_component(dir "${path}" DIRECTORY)
  # A leading newline lets "\n#..." find a directive on the first line too.
  set(text "\n${text}")
  set(result "")
  while(TRUE)
    string(REGEX MATCH "\n[ \t]*#[ \t]*include[ \t]*[\"<]([^\">\n]*)[\">][^\n]*" directive "${text}")
    if(NOT directive)
      break()
    endif()
    set(name "${CMAKE_MATCH_1}")
    # Like the preprocessor with -I IDL_DIR: the including file's folder first, then IDL_DIR.
    if(EXISTS "${dir}/${name}")
      set(included "${dir}/${name}")
    elseif(EXISTS "${IDL_DIR}/${name}")
      set(included "${IDL_DIR}/${name}")
    else()
      message(FATAL_ERROR "generate_schemas: ${path}: #include \"${name}\" not found (looked in ${dir} and ${IDL_DIR})")
    endif()
    get_filename_component(included "${included}" REALPATH)
    string(FIND "${text}" "${directive}" at)
    string(LENGTH "${directive}" length)
    string(SUBSTRING "${text}" 0 ${at} before)
    math(EXPR after_at "${at} + ${length}")
    string(SUBSTRING "${text}" ${after_at} -1 text)
    pogo_idl_inline("${included}" included_text)
    string(APPEND result "${before}\n\n${included_text}")
  endwhile()
  string(APPEND result "${text}")
  string(REGEX REPLACE "\n[ \t]*#[^\n]*" "" result "${result}")
  string(REGEX REPLACE "^\n+" "" result "${result}")
  set(${out_var} "${result}" PARENT_SCOPE)
endfunction()

# Walks the tokens of one file's own text (comments and preprocessor lines removed) and records, in global
# properties, each struct's scoped name, file and @key flag, and every identifier used inside struct bodies.
function(pogo_idl_scan file_name text)
  string(REGEX REPLACE "//[^\n]*" "" code "${text}")
  string(REGEX REPLACE "/\\*([^*]|\\*+[^*/])*\\*+/" "" code "${code}")
  string(REGEX REPLACE "\n[ \t]*#[^\n]*" "" code "\n${code}")
  # ';' would split the token list.
  string(REPLACE ";" " pogo_semicolon " code "${code}")
  string(REGEX MATCHALL "[A-Za-z_][A-Za-z0-9_]*|[{}@]" tokens "${code}")
  set(scopes "")          # stack: module:NAME, struct:SCOPED::NAME, other
  set(pending_kind "")
  set(pending_name "")
  set(expect_name FALSE)
  set(previous "")
  get_property(uses GLOBAL PROPERTY POGO_IDL_USES)
  foreach(token IN LISTS tokens)
    if(expect_name)
      set(pending_name "${token}")
      set(expect_name FALSE)
    elseif(token MATCHES "^(module|struct|union|enum|bitmask|bitset)$" AND NOT previous STREQUAL "@")
      set(pending_kind "${token}")
      set(expect_name TRUE)
    elseif(token STREQUAL "{")
      if(pending_kind STREQUAL "module")
        list(APPEND scopes "module:${pending_name}")
      elseif(pending_kind STREQUAL "struct")
        set(scoped "")
        foreach(scope IN LISTS scopes)
          if(NOT scope MATCHES "^module:(.*)$")
            message(FATAL_ERROR "generate_schemas: ${file_name}: struct ${pending_name} inside a non-module scope")
          endif()
          string(APPEND scoped "${CMAKE_MATCH_1}::")
        endforeach()
        string(APPEND scoped "${pending_name}")
        get_property(structs GLOBAL PROPERTY POGO_IDL_STRUCTS)
        if(scoped IN_LIST structs)
          message(FATAL_ERROR "generate_schemas: ${file_name}: struct ${scoped} is defined twice")
        endif()
        foreach(other IN LISTS structs)
          if(other MATCHES "(^|::)${pending_name}$")
            message(FATAL_ERROR "generate_schemas: ${file_name}: structs ${other} and ${scoped} share a simple name")
          endif()
        endforeach()
        set_property(GLOBAL APPEND PROPERTY POGO_IDL_STRUCTS "${scoped}")
        set_property(GLOBAL PROPERTY "POGO_IDL_FILE_${scoped}" "${file_name}")
        set_property(GLOBAL PROPERTY "POGO_IDL_KEYED_${scoped}" false)
        list(APPEND scopes "struct:${scoped}")
      else()
        list(APPEND scopes "other")
      endif()
      set(pending_kind "")
    elseif(token STREQUAL "}")
      if(NOT scopes)
        message(FATAL_ERROR "generate_schemas: ${file_name}: unbalanced '}'")
      endif()
      list(POP_BACK scopes)
    elseif(token STREQUAL "pogo_semicolon")
      set(pending_kind "")  # a forward declaration or typedef
    else()
      list(LENGTH scopes depth)
      if(depth GREATER 0)
        list(GET scopes -1 innermost)
      else()
        set(innermost "")
      endif()
      if(pending_kind STREQUAL "struct")
        list(APPEND uses "${token}")  # a base type: struct Derived : Base {
      elseif(innermost MATCHES "^struct:(.*)$")
        if(previous STREQUAL "@" AND token STREQUAL "key")
          set_property(GLOBAL PROPERTY "POGO_IDL_KEYED_${CMAKE_MATCH_1}" true)
        elseif(NOT previous STREQUAL "@")
          list(APPEND uses "${token}")
        endif()
      endif()
    endif()
    set(previous "${token}")
  endforeach()
  if(scopes)
    message(FATAL_ERROR "generate_schemas: ${file_name}: unbalanced '{'")
  endif()
  set_property(GLOBAL PROPERTY POGO_IDL_USES "${uses}")
endfunction()

set_property(GLOBAL PROPERTY POGO_IDL_STRUCTS "")
set_property(GLOBAL PROPERTY POGO_IDL_USES "")
foreach(name IN LISTS idl_names)
  set(path "${IDL_DIR}/${name}.idl")
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "generate_schemas: ${path} does not exist")
  endif()
  file(READ "${path}" own_text)
  pogo_idl_scan("${name}.idl" "${own_text}")
  get_filename_component(path "${path}" REALPATH)
  set_property(GLOBAL PROPERTY POGO_IDL_SEEN "")
  pogo_idl_inline("${path}" "idl_text_${name}")
  if(idl_text_${name} MATCHES "\\)pogo_idl\"")
    message(FATAL_ERROR "generate_schemas: ${name}.idl contains the raw-string delimiter )pogo_idl\"")
  endif()
endforeach()

get_property(structs GLOBAL PROPERTY POGO_IDL_STRUCTS)
get_property(uses GLOBAL PROPERTY POGO_IDL_USES)
set(texts "")
set(entries "")
set(used_files "")
set(count 0)
foreach(scoped IN LISTS structs)
  string(REGEX REPLACE "^.*::" "" simple "${scoped}")
  get_property(keyed GLOBAL PROPERTY "POGO_IDL_KEYED_${scoped}")
  # A keyed struct is a topic's type even when another uses it (a frame's sequence of poses).
  if(simple IN_LIST uses AND NOT keyed)
    continue()
  endif()
  get_property(file_name GLOBAL PROPERTY "POGO_IDL_FILE_${scoped}")
  string(REGEX REPLACE "\\.idl$" "" stem "${file_name}")
  if(NOT stem IN_LIST used_files)
    list(APPEND used_files "${stem}")
    string(APPEND texts "// ${file_name} with its includes inlined.\n"
           "constexpr std::string_view kIdl${stem} = R\"pogo_idl(${idl_text_${stem}})pogo_idl\";\n\n")
  endif()
  string(APPEND entries "    TypeSchema{\"${scoped}\", kIdl${stem}, ${keyed}},\n")
  math(EXPR count "${count} + 1")
endforeach()
if(count EQUAL 0)
  message(FATAL_ERROR "generate_schemas: no top-level struct in ${IDL_NAMES}")
endif()

file(WRITE "${OUTPUT}"
"// Generated by idl/schemas/generate_schemas.cmake from ${IDL_NAMES}: do not edit.
#include <array>
#include <span>
#include <string_view>

#include \"pogo/schemas/schemas.hpp\"

namespace pogo::schemas {
namespace {

${texts}constexpr std::array<TypeSchema, ${count}> kSchemas{
${entries}};

}  // namespace

std::span<const TypeSchema> all() { return kSchemas; }

}  // namespace pogo::schemas
")
