// Stand-ins for four GLX functions, exported by headless executables.
//
// Why: Debian's VTK 9.1 is built against GLEW 2.2 for GLX, and GLEW's initialisation asks
// GLX for the current display and for function pointers even when the context is an
// OSMesa one. With no X server those calls fail and VTK draws nothing. Exported from the
// executable (ENABLE_EXPORTS), these definitions win the dynamic symbol lookup and answer
// from OSMesa instead. Never link this file into the GUI, which uses the real GLX.

#include <GL/osmesa.h>

#include <cstring>

extern "C" {

void* glXGetCurrentDisplay();
int glXQueryVersion(void*, int* major, int* minor);
const char* glXGetClientString(void*, int);

// GLEW also looks the GLX functions up by name: answer with the stand-ins below.
__attribute__((visibility("default"))) void* glXGetProcAddressARB(const unsigned char* name) {
  const char* n = reinterpret_cast<const char*>(name);
  if (std::strcmp(n, "glXGetCurrentDisplay") == 0)
    return reinterpret_cast<void*>(&glXGetCurrentDisplay);
  if (std::strcmp(n, "glXQueryVersion") == 0) return reinterpret_cast<void*>(&glXQueryVersion);
  if (std::strcmp(n, "glXGetClientString") == 0)
    return reinterpret_cast<void*>(&glXGetClientString);
  return reinterpret_cast<void*>(OSMesaGetProcAddress(n));
}

__attribute__((visibility("default"))) void* glXGetProcAddress(const unsigned char* name) {
  return glXGetProcAddressARB(name);
}

// GLEW only checks that a display exists; it never dereferences it.
__attribute__((visibility("default"))) void* glXGetCurrentDisplay() {
  static int display_stand_in;
  return &display_stand_in;
}

__attribute__((visibility("default"))) int glXQueryVersion(void*, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return 1;
}

__attribute__((visibility("default"))) const char* glXGetClientString(void*, int) { return ""; }

}  // extern "C"
