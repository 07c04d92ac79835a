# The file formats' shared pieces (libs/json_fields, libs/episodes).
fsnav_test(formats json_fields LIBS fsnav_json_fields)
# The one fsnav-episodes/1 parser, read by the sim and by fsnav-eval.
fsnav_test(formats episodes LIBS fsnav_episodes LABELS sim eval)
