fsnav_test(gate verification_gate LIBS fsnav_gate)
fsnav_test(gate service LIBS fsnav_gate LABELS multiprocess)
add_dependencies(test_gate_service verification_gate)
