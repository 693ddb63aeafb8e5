# ctest bt_node_reference_doc: docs/nodes.md must be exactly what
# `bt_check --node-reference` generates from the registered node types.
# Usage: cmake [-DEMULATOR=<emulator|args>] -DBT_CHECK=<bt_check> -DDOC=<docs/nodes.md> -P check_node_reference.cmake
string(REPLACE "|" ";" emulator "${EMULATOR}")
execute_process(COMMAND ${emulator} ${BT_CHECK} --node-reference
  OUTPUT_VARIABLE generated RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "bt_check --node-reference failed (${status})")
endif()
file(READ ${DOC} committed)
if(NOT generated STREQUAL committed)
  message(FATAL_ERROR "${DOC} differs from the node registrations; regenerate it:\n"
    "  bt_check --node-reference > docs/nodes.md")
endif()
