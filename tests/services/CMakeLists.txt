# Every service and tool executable's command line, run as a process: the shared parser refuses
# what it does not know (exit 2) and --help prints the usage (exit 0), before anything starts.
fsnav_test(services command_line LABELS multiprocess)
add_dependencies(test_services_command_line
  sim_bridge reactive_base memory_store verification_gate deliberator vlm_proxy
  fsnav-ctl fsnav-spy fsnav-launch fsnav-map fsnav-eval)
