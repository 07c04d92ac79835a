fsnav_test(delib skills LIBS fsnav_delib)
fsnav_test(delib schema LIBS fsnav_slow)
fsnav_test(delib loops LIBS fsnav_delib)
fsnav_test(delib service LIBS fsnav_delib LABELS multiprocess)
