// A placeholder libPhantomIOLib42.so: only so that a stand-in libHD.so can
// depend on a library the loader will not find.
extern "C" __attribute__((visibility("default"))) int standin_phantomio_version() { return 42; }
