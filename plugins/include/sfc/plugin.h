/*
 * SFC Brick plugin ABI: the stable C boundary between the host process and a plugin library.
 *
 * A plugin is a shared library that exports one data symbol, `sfc_plugin`, of type
 * `sfc_plugin_descriptor`. The host reads it right after dlopen, before calling any plugin code:
 * ABI version, name, kind, ports and config schema are plain data, so `sfc-brick plugins` and
 * `sfc-brick validate` inspect a plugin set without starting anything.
 *
 * Lifecycle, all on the module's own thread except create/destroy:
 *   create(host, config_json, &instance) -> start(instance) -> process(...)* -> stop(instance)
 *   -> destroy(instance)
 * A sensor (no inputs) is driven by process(instance, SFC_TICK, NULL) calls in a loop; each call
 * emits what is ready and returns within its watchdog time (block at most ~100 ms waiting for data).
 * A fusion or comms module gets process(instance, input_index, frame) per arriving frame.
 * Frames are immutable and reference counted; the host owns their memory (see frames.h).
 *
 * Compatibility: a host accepts a plugin whose abi_major equals SFC_ABI_MAJOR and whose abi_minor is
 * not newer than the host's. New fields are only ever appended, and struct_size tells which exist.
 *
 * C++ authors do not fill this by hand: see sfc/plugin.hpp, which generates the descriptor and keeps
 * exceptions from crossing the boundary.
 */
#ifndef SFC_PLUGIN_H
#define SFC_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#include "sfc/frames.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SFC_ABI_MAJOR 1
#define SFC_ABI_MINOR 2

/* The exported descriptor's symbol name, for dlsym. */
#define SFC_PLUGIN_SYMBOL "sfc_plugin"

#if defined(__GNUC__)
#define SFC_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define SFC_PLUGIN_EXPORT
#endif

typedef enum sfc_kind {
  SFC_KIND_SENSOR = 1,
  SFC_KIND_FUSION = 2,
  SFC_KIND_COMMS = 3
} sfc_kind;

/* Return codes of every plugin entry point. */
typedef enum sfc_status {
  SFC_OK = 0,
  SFC_ERROR = 1,         /* this call failed; the host counts it and restarts the module */
  SFC_END_OF_STREAM = 2, /* a sensor has nothing more to produce (a replay that ended) */
  SFC_FATAL = 3          /* the module cannot work at all (bad device, bad config): no restart */
} sfc_status;

typedef enum sfc_log_level {
  SFC_LOG_DEBUG = 0,
  SFC_LOG_INFO = 1,
  SFC_LOG_WARN = 2,
  SFC_LOG_ERROR = 3
} sfc_log_level;

/* The input index a sensor's process() receives: "produce what is ready". */
#define SFC_TICK UINT32_MAX

typedef struct sfc_port {
  const char* name;       /* [a-z][a-z0-9_]*, unique among the plugin's inputs or outputs */
  uint32_t frame_type;    /* sfc_frame_type; SFC_FRAME_ANY on an input accepts every type */
  const char* description;
} sfc_port;

/*
 * What the host offers a plugin instance. Valid from create() until destroy() returns; every
 * function is thread-safe. `context` is the host's and is passed back unchanged.
 */
typedef struct sfc_host {
  uint32_t struct_size;
  uint16_t abi_major;
  uint16_t abi_minor;
  void* context;
  const char* brick_id;
  const char* module_name;

  /* A new frame whose payload the caller fills before emitting it. NULL when out of memory. */
  sfc_frame* (*frame_create)(void* context, uint32_t frame_type, uint64_t payload_size);
  void (*frame_retain)(const sfc_frame* frame);
  void (*frame_release)(const sfc_frame* frame);
  /* Sends a frame on an output port; takes over the caller's reference. From then on the frame
   * is immutable. The host stamps brick id and, when zero, sequence number and timestamp.
   * May block when a downstream queue with the `block` policy is full. */
  sfc_status (*emit)(void* context, uint32_t output_index, sfc_frame* frame);
  void (*log)(void* context, sfc_log_level level, const char* message);
  /* The reason for the last error return; shown in health and logs. */
  void (*set_error)(void* context, const char* message);
  /* Non-zero once the host wants the module to stop: long process() calls should return. */
  int (*stop_requested)(void* context);
  int64_t (*now_ns)(void* context); /* CLOCK_REALTIME, nanoseconds */
} sfc_host;

typedef struct sfc_plugin_descriptor {
  uint32_t struct_size; /* sizeof(sfc_plugin_descriptor) as the plugin was built */
  uint16_t abi_major;
  uint16_t abi_minor;
  const char* name;        /* [a-z][a-z0-9_-]*, the name manifests use */
  const char* version;     /* the plugin's own version, semantic versioning */
  const char* description; /* one line */
  uint32_t kind;           /* sfc_kind */
  uint32_t input_count;
  const sfc_port* inputs;
  uint32_t output_count;
  const sfc_port* outputs;
  const char* config_schema; /* JSON Schema of the config block; "{}" when none */

  /* config_json is the manifest's config block, validated and with defaults filled. On failure
   * create() calls host->set_error and returns SFC_ERROR or SFC_FATAL; instance stays unset. */
  sfc_status (*create)(const sfc_host* host, const char* config_json, void** instance);
  sfc_status (*start)(void* instance);
  sfc_status (*process)(void* instance, uint32_t input_index, const sfc_frame* frame);
  sfc_status (*stop)(void* instance);
  void (*destroy)(void* instance);
} sfc_plugin_descriptor;

#ifdef __cplusplus
}
#endif

#endif /* SFC_PLUGIN_H */
