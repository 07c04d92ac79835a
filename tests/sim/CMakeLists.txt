fsnav_test(sim building LIBS fsnav_sim)
fsnav_test(sim gibson LIBS fsnav_sim)
