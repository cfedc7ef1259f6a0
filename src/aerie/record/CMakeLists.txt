# Recording and replay: the per-frame messages (CDR with ROS 2 .msg schemas), shared with the
# viewer's stream. On core and flight (the UAV detail record).
set(AERIE_RECORD_SOURCES frame_message.cpp mcap.cpp recorder.cpp replay.cpp
  export_csv.cpp)
# OBJECT, as flight is: the recorder handler registers with the Factory from a static
# initialiser that nothing references.
add_library(aerie_record OBJECT ${AERIE_RECORD_SOURCES})
add_library(aerie::record ALIAS aerie_record)
aerie_module_includes(aerie_record record)
find_package(zstd REQUIRED)  # Debian libzstd-dev
target_link_libraries(aerie_record PUBLIC aerie_base aerie_core aerie_flight
  PRIVATE zstd::libzstd_shared aerie_options)

aerie_add_test(aerie_record_tests SOURCES test/frame_message_test.cpp test/mcap_test.cpp
  test/recorder_test.cpp test/replay_test.cpp
  DEPS aerie_record aerie_flight PREFIX record)

# The independent reader: @mcap/core (interop/) reads a complete recording with its indexed
# reader and a run killed with SIGKILL with its stream reader, and decodes the CDR from the
# schemas' own text.
aerie_node_test(record.mcap_core_reads_a_recording test/mcap_interop.cjs $<TARGET_FILE:aerie>
  ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo2.epp ${CMAKE_CURRENT_BINARY_DIR} complete)
aerie_node_test(record.a_killed_run_keeps_all_but_the_last_second test/mcap_interop.cjs
  $<TARGET_FILE:aerie> ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo2.epp ${CMAKE_CURRENT_BINARY_DIR}
  killed)
aerie_node_test(record.an_interrupted_run_closes_its_recording test/mcap_interop.cjs
  $<TARGET_FILE:aerie> ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo2.epp ${CMAKE_CURRENT_BINARY_DIR}
  interrupted)

# The command line: outputs are checked with the others, before the first frame.
block()
  set(demo2 ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo2.epp)
  aerie_expect(record.run_refuses_an_unwritable_recording 2
    "aerie: --record: cannot write /nonexistent-dir/r.mcap: No such file or directory"
    $<TARGET_FILE:aerie> run --fast --duration 1 --quiet ${demo2} --record /nonexistent-dir/r.mcap)
  aerie_expect(record.run_refuses_a_recording_naming_another_output 2
    "two outputs name one file: .*same.out \\(--stats and --record\\)"
    $<TARGET_FILE:aerie> run --fast --duration 1 ${demo2}
    --stats ${CMAKE_CURRENT_BINARY_DIR}/same.out --record ${CMAKE_CURRENT_BINARY_DIR}/same.out)
  aerie_expect(record.record_every_needs_record 2 "--record-every requires --record"
    $<TARGET_FILE:aerie> run --fast --duration 1 ${demo2} --record-every 5)
  aerie_expect(record.run_reports_a_failed_recording_write 1
    "aerie: cannot write /dev/full: No space left on device"
    $<TARGET_FILE:aerie> run --fast --duration 2 --quiet ${demo2} --record /dev/full)
  aerie_expect(record.replay_refuses_a_file_that_is_not_mcap 2
    "demo2.epp: byte 0: not an MCAP file \\(bad magic\\)"
    $<TARGET_FILE:aerie> replay ${demo2} --fast)
  aerie_expect(record.export_refuses_a_missing_recording 2
    "aerie: cannot read /nonexistent/r.mcap: No such file or directory"
    $<TARGET_FILE:aerie> export /nonexistent/r.mcap --csv ${CMAKE_CURRENT_BINARY_DIR}/none.csv)
  aerie_expect(record.replay_plays_a_seed_recording 0
    "replaying .*demo2_one_uav.mcap: 4 players at 50 Hz.*replayed 6 frames, t = 0 to 0.1 s"
    $<TARGET_FILE:aerie> replay ${CMAKE_SOURCE_DIR}/fuzz/corpus/record_mcap/demo2_one_uav.mcap
    --speed 16)
  aerie_expect(record.export_says_a_recording_is_cut_short 0
    "wrote 0 rows \\(0 frames\\).*note: .*demo2_cut.mcap is cut short"
    $<TARGET_FILE:aerie> export ${CMAKE_SOURCE_DIR}/fuzz/corpus/record_mcap/demo2_cut.mcap
    --csv ${CMAKE_CURRENT_BINARY_DIR}/cut.csv)
endblock()

# aerie replay --dis, decoded by open-dis: every recorded player arrives with its callsign.
aerie_node_test(record.replay_sends_the_recorded_players_as_dis test/replay_dis.cjs
  $<TARGET_FILE:aerie> ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo2.epp ${CMAKE_CURRENT_BINARY_DIR})
