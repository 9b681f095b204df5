/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bilayer_io.h: the I/O ring's public interface: HDF5 checkpoints (the engine's full state and
 * the observers' accumulators) and the H5MD output. The only ring that includes hdf5.h; it
 * reaches the engine through its public API and a step hook (bl_sim_add_hook). */
#ifndef BL_IO_H
#define BL_IO_H

#include "bilayer.h"

/* ---- checkpoints: the engine's state, to continue bit-identically ---- */
bl_status bl_sim_checkpoint(bl_sim *sim, const char *path);
/* A new simulation from a checkpoint (observers and scripted plate motions are not saved). */
bl_status bl_sim_restore(const char *path, bl_sim **out, char *err, size_t errlen);
/* The checkpoint's state into sim, which a scenario built again with the same species, particles,
 * box and dt and the same observers (bilayer resume); observers' accumulators included. A scene
 * or observers other than the checkpoint's: BL_EINVAL, the difference named (callers say who
 * asked: "resume:", "sim:restore:"). */
bl_status bl_sim_resume(bl_sim *sim, const char *path);
/* A checkpoint's saved text for key (malloc'ed, NULL when absent), and its step. */
char *bl_checkpoint_meta(const char *path, const char *key, unsigned long long *step);
/* Marks a checkpoint as one whose scenario then ran to its end (metadata "finished"): bilayer
 * resume then says so instead of running the rest again. */
#define BL_CHECKPOINT_FINISHED "finished"
bl_status bl_checkpoint_mark_finished(const char *path);

/* ---- HDF5 output (H5MD 1.1 layout, see docs/output.md) ---- */
typedef struct bl_output bl_output;
/* Opens path for writing; an existing file is an error unless overwrite. Particle frames are
 * written every `interval` s, observers and buffers flushed every `flush` s of wall time. */
bl_status bl_output_open(bl_sim *sim, const char *path, int overwrite, double interval,
                         double flush, bl_output **out);
/* A resumed run's output: the existing file continued, its frames after `step` cut off (an
 * error where there is none, or it is not this run's output: another directory's). Nothing in
 * the file changes until the checkpoint is restored (bl_sim_resume calls
 * bl_output_resume_commit): a resume refused before that (another scene, a damaged checkpoint)
 * leaves the output as it was. */
bl_status bl_output_reopen(bl_sim *sim, const char *path, uint64_t step, double interval,
                           double flush, bl_output **out);
bl_status bl_output_resume_commit(bl_output *o);
bl_status bl_output_attr(bl_output *o, const char *key, const char *value);
bl_status bl_output_flush(bl_output *o);
bl_status bl_output_close(bl_output *o); /* writes the observers' final results */
bl_output *bl_sim_output(const bl_sim *sim);
/* BL_OK if h5path is an output file (particle frames under /particles/<species>/position);
 * else one sentence in err naming the file and what it is: missing, not HDF5, a checkpoint,
 * another program's file. */
bl_status bl_output_check(const char *h5path, char *err, size_t errlen);
/* LAMMPS text dump of every frame of an output file (OVITO reads it); an existing dumppath is
 * an error unless overwrite. */
bl_status bl_output_export_lammps(const char *h5path, const char *dumppath, int overwrite,
                                  char *err, size_t errlen);

/* ---- reading any HDF5 file, for the plot and export commands ---- */
/* A whole dataset of doubles (malloc'ed into *out); its element count, 0 on failure. */
size_t bl_h5_read_doubles(const char *file, const char *path, double **out);
/* The names of a group's members (at most max); their count, -1 on failure. */
int bl_h5_list(const char *file, const char *group, char (*names)[64], int max);
/* A numeric or string attribute of an object; 1 when found. */
int bl_h5_read_attr(const char *file, const char *obj, const char *name, double *value);
int bl_h5_read_attr_string(const char *file, const char *obj, const char *name, char *out,
                           size_t len);

/* ---- a results table (bilayer sweep collect) ---- */
/* One column: `values` (nrows doubles) or, when `text` is set, nrows strings. */
typedef struct {
  const char *name;
  const double *values;
  const char *const *text;
} bl_table_column;
/* Writes (replacing) path with the columns under /table and attrs, nattrs key-value pairs of
 * strings (attrs[2k], attrs[2k+1]), on the root; else BL_EIO and the reason in err. */
bl_status bl_table_write(const char *path, const bl_table_column *cols, int ncols, size_t nrows,
                         const char *const *attrs, int nattrs, char *err, size_t errlen);

#endif
