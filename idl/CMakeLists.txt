# DDS types: one .idl per type, compiled by fastddsgen at build time into the build tree
# (generated code is never committed). Consumers include "ModalState.h" etc.
set(DSIM_IDL_TYPES ObjectSpec ModalState ModalStateBatch NodeTiming Ownership Command SensorSample PredictedPose PredictionEvent SoundEvent)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${gen_dir})
set(gen_sources)
set(gen_headers)
foreach(type ${DSIM_IDL_TYPES})
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/${type}.idl)
  set(outs ${gen_dir}/${type}.cxx ${gen_dir}/${type}.h
           ${gen_dir}/${type}PubSubTypes.cxx ${gen_dir}/${type}PubSubTypes.h)
  add_custom_command(OUTPUT ${outs}
    COMMAND ${FASTDDSGEN} -replace -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${gen_dir} ${idl}
    DEPENDS ${idl} ${CMAKE_CURRENT_SOURCE_DIR}/ObjectSpec.idl ${CMAKE_CURRENT_SOURCE_DIR}/ModalState.idl
    COMMENT "fastddsgen ${type}.idl"
    VERBATIM)
  list(APPEND gen_sources ${gen_dir}/${type}.cxx ${gen_dir}/${type}PubSubTypes.cxx)
  list(APPEND gen_headers ${gen_dir}/${type}.h ${gen_dir}/${type}PubSubTypes.h)
endforeach()

# The topic table (topics.h) and each type's IDL flattened into one text (its schema).
set(idl_files)
foreach(type ${DSIM_IDL_TYPES})
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${type}.idl)
endforeach()
add_custom_command(OUTPUT ${gen_dir}/idl_schemas.cc
  COMMAND ${CMAKE_COMMAND} -DIDL_DIR=${CMAKE_CURRENT_SOURCE_DIR} "-DTYPES=${DSIM_IDL_TYPES}"
          -DOUT=${gen_dir}/idl_schemas.cc -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/flatten_idl.cmake
  DEPENDS ${idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/flatten_idl.cmake
  COMMENT "flatten idl/*.idl into schemas"
  VERBATIM)

add_library(dsim_idl ${gen_sources} ${gen_headers} topics.cc topics.h topic_types.h ${gen_dir}/idl_schemas.cc)
add_library(dsim::idl ALIAS dsim_idl)
set_target_properties(dsim_idl PROPERTIES EXPORT_NAME idl)
target_compile_features(dsim_idl PUBLIC cxx_std_17)
target_include_directories(dsim_idl PUBLIC
  $<BUILD_INTERFACE:${gen_dir}>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/dsim/idl>)
target_link_libraries(dsim_idl PUBLIC fastrtps fastcdr)
install(TARGETS dsim_idl EXPORT dsimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${gen_headers} topics.h topic_types.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dsim/idl)
foreach(type ${DSIM_IDL_TYPES})
  install(FILES ${type}.idl DESTINATION ${CMAKE_INSTALL_DATADIR}/dsim/idl)
endforeach()

dsim_add_test(NAME idl_test SOURCES test/modal_state_size_test.cc test/topics_test.cc LIBS dsim::idl)
install(FILES dsim_qos.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/dsim)

# A UDP-only variant of the profiles (no shared memory): every sample crosses the UDP
# transport, as tests across network namespaces, packet captures and fault injection need.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/dsim_qos.xml qos_xml)
string(REPLACE "          <transport_id>dsim_shm</transport_id>\n" "" qos_udp_xml "${qos_xml}")
string(REPLACE "<profiles>" "<profiles>\n    <!-- dsim_qos_udp.xml: generated from dsim_qos.xml without shared memory. -->" qos_udp_xml "${qos_udp_xml}")
file(WRITE ${CMAKE_BINARY_DIR}/share/dsim_qos_udp.xml "${qos_udp_xml}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS dsim_qos.xml)
install(FILES ${CMAKE_BINARY_DIR}/share/dsim_qos_udp.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/dsim)

# A variant with ModalState published asynchronously: Fast DDS's sending thread packs a step's
# states into fewer RTPS messages, at the price of that thread's wake-up in every state's
# latency (the default writes synchronously).
string(REPLACE "<publishMode><kind>SYNCHRONOUS</kind></publishMode>"
       "<publishMode><kind>ASYNCHRONOUS</kind></publishMode>" qos_async_xml "${qos_xml}")
if(qos_async_xml STREQUAL qos_xml)
  message(FATAL_ERROR "dsim_qos.xml: no synchronous publish mode to replace for dsim_qos_async.xml")
endif()
string(REPLACE "<profiles>" "<profiles>\n    <!-- dsim_qos_async.xml: generated from dsim_qos.xml with ModalState published asynchronously. -->" qos_async_xml "${qos_async_xml}")
file(WRITE ${CMAKE_BINARY_DIR}/share/dsim_qos_async.xml "${qos_async_xml}")
install(FILES ${CMAKE_BINARY_DIR}/share/dsim_qos_async.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/dsim)
