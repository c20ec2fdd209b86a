/*
 * SFC Brick frames: the typed, immutable, reference-counted buffers that cross the plugin boundary.
 *
 * A frame is one allocation made by the host: this header, then a payload whose layout depends on
 * `type`. Every payload starts with a fixed struct below, followed by its arrays in the order the
 * comment names; each array starts on an 8-byte boundary (sfc_payload_align). Numbers are in the
 * host's native byte order: frames never leave the process (comms plugins serialize them to IDL).
 * Lengths are in metres, angles in radians, times in nanoseconds since the Unix epoch.
 *
 * The payload may be written only between frame_create() and emit(); afterwards the frame is
 * shared read-only by every consumer.
 */
#ifndef SFC_FRAMES_H
#define SFC_FRAMES_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum sfc_frame_type {
  SFC_FRAME_ANY = 0, /* only as an input port's type: accepts every frame */
  SFC_FRAME_RANGE_PROFILE = 1,
  SFC_FRAME_RANGE_IMAGE = 2,
  SFC_FRAME_POINT_CLOUD = 3,
  SFC_FRAME_MESH = 4,
  SFC_FRAME_LABELED_MESH = 5,
  SFC_FRAME_SUPERQUADRIC_SET = 6,
  SFC_FRAME_ENCODED_REPORT = 7,
  SFC_FRAME_SIGNAL_1D = 8,
  SFC_FRAME_HEALTH = 9,
  SFC_FRAME_ALARM = 10, /* since ABI 1.1 */
  SFC_FRAME_TYPE_COUNT = 11
} sfc_frame_type;

typedef struct sfc_pose {
  double position[3];
  double orientation[4]; /* unit quaternion w, x, y, z */
} sfc_pose;

typedef struct sfc_frame {
  uint32_t struct_size;
  uint32_t type;         /* sfc_frame_type */
  uint64_t sequence;     /* per output port, from 1; gaps mean frames were dropped upstream */
  int64_t timestamp_ns;  /* acquisition time */
  uint64_t frame_id;     /* groups frames of one acquisition, e.g. the scan id of its profiles */
  char brick_id[64];     /* NUL-terminated, stamped by the host */
  char source[64];       /* "module.port" that emitted it, stamped by the host */
  sfc_pose pose;         /* sensor pose at acquisition, in the brick's frame */
  uint64_t payload_size; /* bytes */
  void* payload;         /* 16-byte aligned; writable only before emit() */
  /* Since ABI 1.2 (the host allocates every frame, so these exist whatever ABI the plugin speaks).
   * An inspection is one vehicle scanned in one or more passes. When a module emits a frame with
   * inspection_id 0 while it processes an input frame, the host copies the three fields from that
   * input, so 1.0/1.1 plugins carry inspections through unchanged. */
  uint64_t inspection_id; /* 0: not part of an inspection */
  uint32_t pass_index;    /* pass within the inspection, from 0 */
  uint32_t inspection_flags; /* sfc_inspection_flag bits */
} sfc_frame;

/* sfc_frame.inspection_flags (ABI 1.2). */
enum {
  SFC_ENDS_PASS = 1u << 0,        /* the last frame of its pass */
  SFC_ENDS_INSPECTION = 1u << 1,  /* the last frame of its inspection (implies SFC_ENDS_PASS) */
  SFC_PROVISIONAL = 1u << 2       /* a result a later frame of the same inspection supersedes */
};

#define sfc_payload_align(n) (((n) + 7u) & ~(uint64_t)7u)

/* SFC_FRAME_RANGE_PROFILE: one laser profile.  Follows: uint16_t range[columns]. */
typedef struct sfc_range_profile {
  uint32_t columns;
  uint16_t bins;           /* range bins of the sensor, e.g. 256 */
  uint16_t no_measurement; /* the range value meaning "nothing seen" */
  uint32_t profile_index;  /* position in its scan */
  uint32_t reserved;
} sfc_range_profile;

/* SFC_FRAME_RANGE_IMAGE: profiles stacked into an image, row r = profile r.
 * Follows: uint16_t range[width * height]; then, if has_profile_poses, sfc_pose pose[height]. */
typedef struct sfc_range_image {
  uint32_t width;  /* columns */
  uint32_t height; /* profiles */
  uint16_t bins;
  uint16_t no_measurement;
  uint32_t has_profile_poses;
} sfc_range_image;

enum {
  SFC_HAS_NORMALS = 1u << 0,
  SFC_HAS_VERTEX_LABELS = 1u << 1,
  SFC_HAS_FACE_LABELS = 1u << 2
};

/* SFC_FRAME_POINT_CLOUD.  Follows: float xyz[3 * count]; if SFC_HAS_NORMALS float normal[3 * count];
 * if SFC_HAS_VERTEX_LABELS int32_t label[count]. */
typedef struct sfc_point_cloud {
  uint64_t count;
  uint32_t flags;
  uint32_t reserved;
} sfc_point_cloud;

/* SFC_FRAME_MESH and SFC_FRAME_LABELED_MESH (the latter has SFC_HAS_VERTEX_LABELS).
 * Follows: float xyz[3 * vertex_count]; if SFC_HAS_NORMALS float normal[3 * vertex_count];
 * uint32_t index[3 * triangle_count]; if SFC_HAS_VERTEX_LABELS int32_t vertex_label[vertex_count];
 * if SFC_HAS_FACE_LABELS int32_t face_label[triangle_count]. Label -1 means "no part". */
typedef struct sfc_mesh {
  uint64_t vertex_count;
  uint64_t triangle_count;
  uint32_t flags;
  uint32_t reserved;
} sfc_mesh;

/* What a fitted part's 15 parameters describe (ABI 1.2; 0 before). */
typedef enum sfc_primitive {
  SFC_PRIMITIVE_SUPERQUADRIC = 0, /* a free superquadric fit */
  SFC_PRIMITIVE_PLANAR_PATCH = 1  /* a sheet: a box superquadric (e1 = e2 = 0.1) spanning the seen
                                     rectangle of a plane, a3 = half its measured thickness; no
                                     deformation. What a one-sided view of a sheet determines. */
} sfc_primitive;

/* One fitted part. params: a1 a2 a3, epsilon1 epsilon2, phi theta psi (Z-Y-Z Euler), tx ty tz,
 * taper kx ky, bending curvature k and bending angle alpha. */
typedef struct sfc_superquadric_part {
  int32_t label;
  uint32_t point_count;
  double params[15];
  double residual_mean;   /* radial distance of the part's points to the surface, metres */
  double residual_median;
  double residual_p95;
  double inlier_fraction;
  uint32_t iterations;
  uint32_t primitive;     /* sfc_primitive (ABI 1.2; 0 before) */
} sfc_superquadric_part;

/* Per part, what the data determined (ABI 1.2): follows the parts when SFC_HAS_PART_DETAILS. */
typedef struct sfc_part_detail {
  double seen_fraction;   /* share of the model's surface that has data within the fit's tolerance */
  double area_m2;         /* area of the part's measured surface */
  uint32_t prior_mask;    /* bit i set: parameter i (params order) came from a prior, not the data */
  uint32_t reserved;
} sfc_part_detail;

/* The whole model a set describes (ABI 1.2): follows the details when SFC_HAS_MODEL_SUMMARY. */
typedef struct sfc_model_summary {
  double coverage;          /* seen share of the undercarriage's footprint, 0..1 */
  double registration_rms;  /* m, point-to-plane RMS of the passes' registration; 0 with one pass */
  double seen_area_m2;      /* area of the integrated surface */
  uint32_t passes;          /* passes integrated */
  uint32_t unexplained_points; /* model vertices no part explains */
  sfc_pose vehicle_frame;   /* the vehicle frame (in which the parts are) in the brick's frame */
} sfc_model_summary;

enum {
  SFC_HAS_PART_DETAILS = 1u << 0,
  SFC_HAS_MODEL_SUMMARY = 1u << 1
};

/* SFC_FRAME_SUPERQUADRIC_SET.  Follows: sfc_superquadric_part part[count]; if SFC_HAS_PART_DETAILS
 * sfc_part_detail detail[count]; if SFC_HAS_MODEL_SUMMARY one sfc_model_summary. */
typedef struct sfc_superquadric_set {
  uint32_t count;
  uint32_t flags; /* SFC_HAS_* above (ABI 1.2; 0 before) */
} sfc_superquadric_set;

/* SFC_FRAME_ENCODED_REPORT: bytes already in a wire format.  Follows: uint8_t data[size]. */
typedef struct sfc_encoded_report {
  char content_type[48]; /* e.g. "application/x-draco", "sfc/superquadric-report" */
  uint64_t size;
} sfc_encoded_report;

/* SFC_FRAME_SIGNAL_1D: evenly spaced samples from the frame's timestamp on.
 * Follows: double sample[count]. */
typedef struct sfc_signal_1d {
  double sample_rate_hz;
  uint64_t count;
  char unit[16]; /* e.g. "cps", "uSv/h", "V" */
} sfc_signal_1d;

/* One module's state in a SFC_FRAME_HEALTH frame. */
typedef struct sfc_module_health {
  char module[64];
  char plugin[64];
  char state[16]; /* "created", "running", "restarting", "failed", "stopped" */
  uint64_t frames_in;
  uint64_t frames_out;
  uint64_t drops;    /* frames dropped by its drop-oldest input queues */
  uint64_t errors;
  uint64_t restarts;
  uint32_t queue_depth;    /* frames waiting, all inputs */
  uint32_t queue_capacity;
  double latency_mean_us;  /* process() wall time since the previous health frame */
  double latency_max_us;
  char last_error[256];
} sfc_module_health;

/* SFC_FRAME_HEALTH.  Follows: sfc_module_health module[count]. */
typedef struct sfc_health {
  uint32_t count;
  uint32_t reserved;
  double uptime_s;
} sfc_health;

typedef enum sfc_alarm_level {
  SFC_ALARM_INFO = 0,
  SFC_ALARM_WARNING = 1,
  SFC_ALARM_ALARM = 2,
  SFC_ALARM_CRITICAL = 3
} sfc_alarm_level;

/* SFC_FRAME_ALARM (ABI 1.1): one conclusion that needs a person, e.g. a dose rate over its threshold
 * or a part under a vehicle that its reference does not have.  Nothing follows the struct. */
typedef struct sfc_alarm {
  char kind[32];      /* e.g. "radiation", "anomaly" */
  int32_t level;      /* sfc_alarm_level */
  uint32_t reserved;
  double value;       /* the measured quantity that raised it, in `unit` */
  char unit[16];      /* e.g. "uSv/h", "m" */
  sfc_pose location;  /* where, in the brick's frame */
  char message[256];  /* one line for the operator */
} sfc_alarm;

#ifdef __cplusplus
}
#endif

#endif /* SFC_FRAMES_H */
