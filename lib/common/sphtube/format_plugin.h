/* The C ABI that snapshot format plugins implement (docs/INTERFACES.md, Plugins).
 *
 * Plain C so that a plugin may be built by any compiler and no C++ type,
 * allocator or exception crosses the boundary. A plugin is a shared object
 * named <format>.so exporting one function, sphtube_format_v1, that returns
 * a pointer to a static sphtube_format_api. The host checks abi_version and
 * struct_size before it touches anything else, so a later ABI may add members
 * at the end without breaking old plugins.
 *
 * Every function that can fail returns a sphtube_status and writes a one-line
 * message (NUL-terminated, truncated to error_size) into error. An input
 * error's message carries the place: "file:line:col: what", "file:line: what"
 * or, for formats without lines, "file: what"; the host shows it unchanged.
 * Functions never throw: a C++ plugin wraps each entry in a try/catch.
 */
#ifndef SPHTUBE_FORMAT_PLUGIN_H
#define SPHTUBE_FORMAT_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SPHTUBE_FORMAT_ABI_VERSION 1
#define SPHTUBE_FORMAT_ENTRY "sphtube_format_v1"

typedef enum sphtube_status {
  SPHTUBE_OK = 0,
  SPHTUBE_END = 1,          /* read: the stream ended cleanly, no snapshot */
  SPHTUBE_INPUT_ERROR = 2,  /* malformed input; the message names the place */
  SPHTUBE_IO_ERROR = 3,     /* cannot open, write, rename, read */
  SPHTUBE_CONFIG_ERROR = 4, /* a request the format cannot honour (option, path kind) */
  SPHTUBE_INTERNAL_ERROR = 5
} sphtube_status;

/* Capability flags. */
#define SPHTUBE_CAN_WRITE 1u
#define SPHTUBE_CAN_READ 2u
#define SPHTUBE_CAN_WRITE_PIPE 4u /* "-" means stdout */
#define SPHTUBE_CAN_READ_PIPE 8u  /* "-" means stdin */

/* What a metadata entry is, so that a format may store it where it belongs
 * (netCDF: scene and history as global attributes, time and step per
 * snapshot). Set by the host on write; on read a plugin may leave
 * SPHTUBE_META_UNKNOWN and the host sorts entries by key. */
typedef enum sphtube_meta_kind {
  SPHTUBE_META_UNKNOWN = 0,
  SPHTUBE_META_SOURCE = 1,    /* "source": "sphtube X.Y.Z" */
  SPHTUBE_META_HISTORY = 2,   /* "history", repeated, oldest first */
  SPHTUBE_META_SCENE = 3,     /* "section.key" of the scene */
  SPHTUBE_META_TIME = 4,      /* "time", shortest round-trip decimal */
  SPHTUBE_META_STEP = 5,      /* "step", a whole number */
  SPHTUBE_META_PARTICLES = 6, /* "particles", the count */
  SPHTUBE_META_INFO = 7       /* run statistics ("steps", "wall_seconds", ...) */
} sphtube_meta_kind;

typedef struct sphtube_meta {
  const char* key;
  const char* value;
  int kind;    /* a sphtube_meta_kind */
  size_t line; /* read: where the entry was, for messages; 0 if the format has no lines */
} sphtube_meta;

typedef struct sphtube_field {
  const char* name;     /* a column of the glossary: "x", "rho", ... */
  const double* values; /* n_particles of them */
} sphtube_field;

/* One snapshot. On write, owned by the host for the duration of the call. On
 * read, owned by the reader until its next read or close. */
typedef struct sphtube_snapshot {
  const char* origin;        /* read: the input's name for messages ("<stdin>", "f.nc") */
  size_t line;               /* read: the line of the field header (0: none) */
  const sphtube_meta* meta;  /* in the order the host wants them written */
  size_t n_meta;
  size_t n_particles;
  const sphtube_field* fields; /* in the order the host asked for them */
  size_t n_fields;
} sphtube_snapshot;

/* Field requirements the reader enforces where it knows the place of each
 * value (line and column, or the index). Every value must be finite. */
#define SPHTUBE_FIELD_POSITIVE 1u
/* >= 0 (u and p). A plugin built before this flag ignores it; the host
 * checks it again, naming the particle. */
#define SPHTUBE_FIELD_NON_NEGATIVE 2u
/* A field the input may lack (a restart column): the reader then returns it
 * with values = NULL. A plugin built before this flag requires the field. */
#define SPHTUBE_FIELD_OPTIONAL 4u

typedef struct sphtube_field_spec {
  const char* name;
  unsigned flags;
} sphtube_field_spec;

/* Writer options: key=value strings, e.g. "deflate" = "4". A format rejects
 * a key it does not know with SPHTUBE_CONFIG_ERROR. */
typedef struct sphtube_option {
  const char* key;
  const char* value;
} sphtube_option;

typedef struct sphtube_writer sphtube_writer;
typedef struct sphtube_reader sphtube_reader;

typedef struct sphtube_format_api {
  uint32_t abi_version; /* SPHTUBE_FORMAT_ABI_VERSION */
  uint32_t struct_size; /* sizeof(sphtube_format_api) */
  const char* name;     /* the format's name, as in --format; also the file name */
  const char* version;  /* the plugin's version */
  const char* summary;  /* one line */
  const char* const* extensions; /* file name endings without the dot, NULL-terminated */
  uint32_t capabilities;         /* SPHTUBE_CAN_* */

  /* Nonzero if the first n bytes of a file look like this format. */
  int (*probe)(const unsigned char* head, size_t n);

  /* Output goes to a temporary beside path; commit renames it into place.
   * close_writer without a successful commit removes the temporary. */
  int (*open_writer)(const char* path, const sphtube_option* options, size_t n_options, sphtube_writer** out,
                     char* error, size_t error_size);
  int (*write)(sphtube_writer* writer, const sphtube_snapshot* snapshot, char* error, size_t error_size);
  int (*commit)(sphtube_writer* writer, char* error, size_t error_size);
  void (*close_writer)(sphtube_writer* writer);

  /* The reader returns the requested fields, in the order asked. */
  int (*open_reader)(const char* path, const sphtube_field_spec* fields, size_t n_fields, sphtube_reader** out,
                     char* error, size_t error_size);
  /* SPHTUBE_OK and *out filled, SPHTUBE_END at the clean end, or an error. */
  int (*read)(sphtube_reader* reader, sphtube_snapshot* out, char* error, size_t error_size);
  void (*close_reader)(sphtube_reader* reader);
} sphtube_format_api;

typedef const sphtube_format_api* (*sphtube_format_entry)(void);

#ifdef __cplusplus
}
#endif

#endif /* SPHTUBE_FORMAT_PLUGIN_H */
