#include "shim.h"

#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MSG_LEN 1024

static _Thread_local jmp_buf* guard = NULL;  // set only while a guarded call runs
static _Thread_local char last_error[MSG_LEN];
static _Thread_local char last_warning[MSG_LEN];
static _Thread_local unsigned long warning_count = 0;

static void on_error(const char* msg) {
  snprintf(last_error, MSG_LEN, "%s", msg ? msg : "unknown MuJoCo error");
  if (guard) {
    longjmp(*guard, 1);
  }
  // An error outside a guarded call: MuJoCo expects the handler not to return, and
  // there is no frame to return to. Fail loudly rather than block or run on.
  fprintf(stderr, "fatal MuJoCo error outside a guarded call: %s\n", last_error);
  abort();
}

static void on_warning(const char* msg) {
  snprintf(last_warning, MSG_LEN, "%s", msg ? msg : "unknown MuJoCo warning");
  warning_count++;
}

void mjshim_install_handlers(void) {
  mju_user_error = on_error;
  mju_user_warning = on_warning;
}

const char* mjshim_last_error(void) { return last_error; }
const char* mjshim_last_warning(void) { return last_warning; }
unsigned long mjshim_warning_count(void) { return warning_count; }

// Runs BODY with the error guard set. On a MuJoCo error control comes back here from
// the longjmp; ON_ERROR then runs (for example, resetting the data) and the call fails.
#define GUARDED(BODY, ON_ERROR)      \
  do {                               \
    jmp_buf buf;                     \
    jmp_buf* saved = guard;          \
    last_error[0] = '\0';            \
    if (setjmp(buf) == 0) {          \
      guard = &buf;                  \
      BODY;                          \
      guard = saved;                 \
      return 0;                      \
    }                                \
    guard = saved;                   \
    ON_ERROR;                        \
    return 1;                        \
  } while (0)

int mjshim_load_xml(const char* path, char* error, int error_sz, mjModel** out) {
  *out = NULL;
  GUARDED(*out = mj_loadXML(path, NULL, error, error_sz), (void)0);
}

// Places `len` bytes in `vfs` as the file `name`; 2 (message in `error`) if they could not be.
static int place(mjVFS* vfs, const char* name, const void* bytes, int len, char* error, int error_sz) {
#ifdef MJSHIM_BUFFER_VFS
  // 3.x and 4.x: the VFS is opaque and copies a buffer in.
  int rc = mj_addBufferVFS(vfs, name, bytes, len);
  if (rc != 0) {
    snprintf(error, error_sz, "could not place `%s` in MuJoCo's virtual file system (code %d)", name, rc);
    return 2;
  }
#else
  // 2.x: a fixed table of files, filled in place.
  int rc = mj_makeEmptyFileVFS(vfs, name, len);
  int index = rc == 0 ? mj_findFileVFS(vfs, name) : -1;
  if (index < 0) {
    snprintf(error, error_sz, "could not place `%s` in MuJoCo's virtual file system (code %d)", name, rc);
    return 2;
  }
  memcpy(vfs->filedata[index], bytes, (size_t)len);
#endif
  return 0;
}

// Places the bytes in `vfs` as `name` and loads them: MJCF text, or an MJB when `mjb`.
static int place_and_load(mjVFS* vfs, const char* name, const void* bytes, int len, int mjb, char* error,
                          int error_sz, mjModel** out) {
  int rc = place(vfs, name, bytes, len, error, error_sz);
  if (rc != 0) {
    return rc;
  }
  *out = mjb ? mj_loadModel(name, vfs) : mj_loadXML(name, vfs, error, error_sz);
  return 0;
}

static int place_and_load_guarded(mjVFS* vfs, const char* name, const void* bytes, int len, int mjb, char* error,
                                  int error_sz, mjModel** out, int* placed) {
  GUARDED(*placed = place_and_load(vfs, name, bytes, len, mjb, error, error_sz, out), (void)0);
}

static int load_from_memory(const char* name, const void* bytes, int len, int mjb, char* error, int error_sz,
                            mjModel** out) {
  *out = NULL;
  // mjVFS is about 2 MB in 2.2 (2000 names of 1000 bytes): on the heap, not the stack.
  mjVFS* vfs = malloc(sizeof(mjVFS));
  if (!vfs) {
    snprintf(error, error_sz, "out of memory for the virtual file system");
    return 2;
  }
  mj_defaultVFS(vfs);
  int placed = 0;
  int rc = place_and_load_guarded(vfs, name, bytes, len, mjb, error, error_sz, out, &placed);
  mj_deleteVFS(vfs);
  free(vfs);
  return rc != 0 ? rc : placed;
}

int mjshim_load_xml_string(const char* name, const char* xml, int len, char* error, int error_sz, mjModel** out) {
  return load_from_memory(name, xml, len, 0, error, error_sz, out);
}

int mjshim_load_mjb(const char* name, const void* mjb, int len, char* error, int error_sz, mjModel** out) {
  return load_from_memory(name, mjb, len, 1, error, error_sz, out);
}

long long mjshim_actuator_count(const mjModel* m) {
#ifdef MJSHIM_NACTUATOR
  return (long long)m->nactuator;
#else
  return (long long)m->nu;
#endif
}

int mjshim_material_has_texture(const mjModel* m, int mat) {
#ifdef MJSHIM_TEXTURE_ROLES
  for (int role = 0; role < mjNTEXROLE; role++) {
    if (m->mat_texid[mat * mjNTEXROLE + role] >= 0) {
      return 1;
    }
  }
  return 0;
#else
  return m->mat_texid[mat] >= 0;
#endif
}

int mjshim_copy_model(const mjModel* m, mjModel** out) {
  *out = NULL;
  GUARDED(*out = mj_copyModel(NULL, m), (void)0);
}

long long mjshim_size_model(const mjModel* m) { return (long long)mj_sizeModel(m); }

int mjshim_save_model(const mjModel* m, void* buffer, long long size) {
  GUARDED(mj_saveModel(m, NULL, buffer, size), (void)0);
}

int mjshim_make_data(const mjModel* m, mjData** out) {
  *out = NULL;
  GUARDED(*out = mj_makeData(m), (void)0);
}

int mjshim_step(const mjModel* m, mjData* d, int nstep) {
  GUARDED(for (int i = 0; i < nstep; i++) mj_step(m, d), mj_resetData(m, d));
}

int mjshim_forward(const mjModel* m, mjData* d) {
  GUARDED(mj_forward(m, d), mj_resetData(m, d));
}

static void kinematics(const mjModel* m, mjData* d, int stages) {
  mj_kinematics(m, d);
  if (stages >= 2) mj_comPos(m, d);
  if (stages >= 3) mj_comVel(m, d);
}

int mjshim_kinematics(const mjModel* m, mjData* d, int stages) {
  GUARDED(kinematics(m, d, stages), mj_resetData(m, d));
}

int mjshim_transition_fd(const mjModel* m, mjData* d, double eps, int centered, double* A, double* B, double* C,
                         double* D) {
  GUARDED(mjd_transitionFD(m, d, eps, centered != 0, A, B, C, D), mj_resetData(m, d));
}

int mjshim_reset_data(const mjModel* m, mjData* d) {
  GUARDED(mj_resetData(m, d), (void)0);
}

int mjshim_set_const(mjModel* m, mjData* d) {
  GUARDED(mj_setConst(m, d), mj_resetData(m, d));
}
