# Participant churn against a long-running participant (README.md here): a survivor with service-like endpoints,
# rounds of leavers that match it and then all leave at one moment. Fails when the survivor dies.
add_executable(pogo_churn churn.cpp)
target_link_libraries(pogo_churn PRIVATE pogo_dds pogo_dds_shm pogo_msgs)
# Test-only fault injection preloaded into the survivor (--widen-us): delays each Fast DDS lease check (widen_shim.cpp).
add_library(pogo_churn_widen MODULE widen_shim.cpp)
target_link_libraries(pogo_churn_widen PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(pogo_churn pogo_churn_widen)
target_compile_definitions(pogo_churn PRIVATE POGO_CHURN_WIDEN_SHIM="$<TARGET_FILE:pogo_churn_widen>")

# Both tests: one survivor, rounds of 14 leavers that match it, live 0.8 s and leave at one moment. Two test knobs make
# the race measurable in seconds (README.md): the leavers' lease is 200 ms (a profile copy under /tmp with only
# leaseDuration/leaseAnnouncement changed; so the survivor checks each leaver's lease every ~0.2 s instead of ~20 s),
# and widen_shim.cpp delays each of the survivor's lease checks by 5 ms (what a busy host does to its event thread).
# Not under the loopback guard: traced by strace, 15 participants on 2 cores do not even match within the bound; every
# participant is created from deploy/dds/profiles.xml (loopback only) all the same.
set(churn_cmd $<TARGET_FILE:pogo_churn> run --leavers 14 --rounds 10 --lease-ms 200 --life-ms 800 --widen-us 5000
    --domain 201 --budget-s 35)
# The avoidance the tools use: their participant profile pogo_tool has a lease (600 s) longer than they live, so the
# survivor never checks their lease and their clean leaving cannot race it. The leavers leave normally. Must pass.
add_test(NAME faults_churn COMMAND ${churn_cmd} --exit normal --leaver-profile pogo_tool)
# The reproducer: the same rounds with leavers on the 200 ms lease. The survivor aborts at PDP.cpp:1140 in ~60% of
# rounds; the test is expected to fail (WILL_FAIL). When it starts to "fail" as a ctest (no abort in 10 rounds),
# Fast DDS no longer has the race and the tools' long lease can go.
add_test(NAME faults_churn_without_avoidance COMMAND ${churn_cmd} --exit normal)
set_tests_properties(faults_churn faults_churn_without_avoidance PROPERTIES RUN_SERIAL TRUE TIMEOUT 60)
set_tests_properties(faults_churn_without_avoidance PROPERTIES WILL_FAIL TRUE)
