// A small C shim over MuJoCo (2.2 and newer) that makes its errors recoverable, and
// hides the few things that moved between releases.
//
// MuJoCo's default error handler prints "Press Enter to exit", blocks on stdin, appends
// to MUJOCO_LOG.TXT and exits the process. The shim installs process-wide handlers that
// never print, never block and never write files: an error inside a guarded call
// longjmps back to that call's setjmp (both in C frames of this file, so no Rust frame
// is ever skipped), the mjData is reset, and the call returns non-zero with the message
// kept per thread. Warnings are counted and kept per thread, not printed.
#ifndef MUJOCO_SHIM_H
#define MUJOCO_SHIM_H

#include <mujoco/mujoco.h>

// Installs the handlers; idempotent. Call before any other MuJoCo function.
void mjshim_install_handlers(void);

// The last error message of this thread ("" if none).
const char* mjshim_last_error(void);
// The last warning message of this thread ("" if none) and this thread's warning count.
const char* mjshim_last_warning(void);
unsigned long mjshim_warning_count(void);

// Guarded calls: 0 on success, 1 if MuJoCo raised an error (message in mjshim_last_error;
// the data, where there is one, has been reset with mj_resetData).
int mjshim_load_xml(const char* path, char* error, int error_sz, mjModel** out);
// Compiles MJCF text held in memory, named `name` (its file name for MuJoCo's messages);
// the text should not include other files. 2 when the text could not be
// placed in MuJoCo's virtual file system (message in `error`).
int mjshim_load_xml_string(const char* name, const char* xml, int len, char* error, int error_sz, mjModel** out);
// Loads a model saved as MJB (mj_saveModel's bytes, of this same MuJoCo release) held in
// memory; `*out` stays NULL, with no message, when MuJoCo refuses the bytes (it only warns).
int mjshim_load_mjb(const char* name, const void* mjb, int len, char* error, int error_sz, mjModel** out);
int mjshim_make_data(const mjModel* m, mjData** out);
// A deep copy of the model (its own memory), or 1 if MuJoCo could not allocate it.
int mjshim_copy_model(const mjModel* m, mjModel** out);
// The size of the model as MuJoCo's binary MJB (mj_sizeModel: an int in 2.2, an mjtSize
// from 3.x), and the model written into buffer (size bytes), or 1 on an error.
long long mjshim_size_model(const mjModel* m);
int mjshim_save_model(const mjModel* m, void* buffer, long long size);
int mjshim_step(const mjModel* m, mjData* d, int nstep);
int mjshim_forward(const mjModel* m, mjData* d);
// The first stages of mj_forward alone, as it runs them: mj_kinematics (the poses of
// bodies, sites and geoms from qpos and the mocap bodies'), then with stages >= 2
// mj_comPos (centres of mass, the motion subspaces), then with stages >= 3 mj_comVel
// (the bodies' velocities); nothing else is recomputed.
int mjshim_kinematics(const mjModel* m, mjData* d, int stages);
int mjshim_reset_data(const mjModel* m, mjData* d);
// MuJoCo's finite-differenced transition of one mj_step from d's state and controls:
// A (nx x nx) and B (nx x nu), row-major, nx = 2 nv + na; d's state is left as it was.
// C and D (the sensors' derivatives, nsensordata rows) may be NULL.
int mjshim_transition_fd(const mjModel* m, mjData* d, double eps, int centered, double* A, double* B, double* C,
                         double* D);
// Recomputes the model's derived constants (subtree masses, ...) after a parameter change.
int mjshim_set_const(mjModel* m, mjData* d);

// Number of actuators: `nactuator` where the release has it (4.x, where `nu` counts
// scalar controls), else `nu`.
long long mjshim_actuator_count(const mjModel* m);

// Whether material `mat` (0 <= mat < nmat) has a texture: 2.x keeps one texture id a
// material, 3.x and 4.x one for each texture role (mjNTEXROLE of them).
int mjshim_material_has_texture(const mjModel* m, int mat);

#endif
