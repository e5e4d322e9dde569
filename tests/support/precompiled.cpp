// The translation unit that builds the suites' precompiled header (tests/CMakeLists.txt,
// USV_PCH): the header is its whole content.
