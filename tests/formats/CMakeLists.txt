# The file formats' shared pieces (libs/json_fields, libs/episodes).
fsnav_test(formats json_fields LIBS fsnav_json_fields)
