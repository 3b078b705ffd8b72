# The contract compiled to C++ (and to Python at build time for the client).
# Explicit protoc commands instead of protobuf_generate(): CMake 3.25's helper prefixes
# the source dir to the import path and breaks `#include "landslide/v1/..."`.
set(PROTO_SRC_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(PROTO_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
set(MESSAGE_PROTOS scenario validation service status)

set(message_srcs)
foreach(name IN LISTS MESSAGE_PROTOS)
  set(p ${PROTO_SRC_DIR}/landslide/v1/${name}.proto)
  set(out ${PROTO_OUT_DIR}/landslide/v1/${name}.pb.cc ${PROTO_OUT_DIR}/landslide/v1/${name}.pb.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND protobuf::protoc -I ${PROTO_SRC_DIR} --cpp_out=${PROTO_OUT_DIR} ${p}
    DEPENDS ${p} protobuf::protoc
    COMMENT "protoc (C++) ${name}.proto" VERBATIM)
  list(APPEND message_srcs ${out})
endforeach()

# Messages only: protobuf, no gRPC. The scene-file layer and landslide-solve use this.
add_library(landslide_proto STATIC ${message_srcs})
target_include_directories(landslide_proto SYSTEM PUBLIC ${PROTO_OUT_DIR})
target_link_libraries(landslide_proto PUBLIC protobuf::libprotobuf)
set_target_properties(landslide_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(LANDSLIDE_BUILD_SERVER)
  set(p ${PROTO_SRC_DIR}/landslide/v1/service.proto)
  set(out ${PROTO_OUT_DIR}/landslide/v1/service.grpc.pb.cc ${PROTO_OUT_DIR}/landslide/v1/service.grpc.pb.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND protobuf::protoc -I ${PROTO_SRC_DIR} --grpc_out=${PROTO_OUT_DIR}
            --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin> ${p}
    DEPENDS ${p} protobuf::protoc gRPC::grpc_cpp_plugin
    COMMENT "protoc (gRPC C++) service.proto" VERBATIM)
  add_library(landslide_grpc STATIC ${out})
  target_link_libraries(landslide_grpc PUBLIC landslide_proto gRPC::grpc++)

  # Python stubs for client/python (system protoc + grpc_python_plugin, not grpc_tools).
  set(PY_OUT ${CMAKE_BINARY_DIR}/python)
  set(py_outputs)
  foreach(name IN LISTS MESSAGE_PROTOS)
    list(APPEND py_outputs ${PY_OUT}/landslide/v1/${name}_pb2.py)
  endforeach()
  list(APPEND py_outputs ${PY_OUT}/landslide/v1/service_pb2_grpc.py)
  set(py_protos)
  foreach(name IN LISTS MESSAGE_PROTOS)
    list(APPEND py_protos ${PROTO_SRC_DIR}/landslide/v1/${name}.proto)
  endforeach()
  add_custom_command(
    OUTPUT ${py_outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PY_OUT}
    COMMAND protobuf::protoc -I ${PROTO_SRC_DIR} --python_out=${PY_OUT} --grpc_python_out=${PY_OUT}
            --plugin=protoc-gen-grpc_python=$<TARGET_FILE:gRPC::grpc_python_plugin> ${py_protos}
    COMMAND ${CMAKE_COMMAND} -E touch ${PY_OUT}/landslide/__init__.py ${PY_OUT}/landslide/v1/__init__.py
    DEPENDS ${py_protos} protobuf::protoc gRPC::grpc_python_plugin
    COMMENT "protoc (Python) landslide.v1" VERBATIM)
  add_custom_target(landslide_python_stubs ALL DEPENDS ${py_outputs})
endif()
