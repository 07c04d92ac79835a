# The layers of docs/architecture.md, checked on the source tree (FSNAV_SOURCE_DIR): who may
# include whom, thin mains, short source files.
fsnav_test(architecture layers)
