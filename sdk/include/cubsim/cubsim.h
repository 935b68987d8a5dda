/*
 * cubsim plugin ABI 1.1 — the whole contract between the cubsim host and a plugin.
 *
 * Rules (see docs/sdk.md):
 *  - Only C crosses this boundary: fixed-width integers, double, float, const char*, and
 *    pointers to structs whose first field is their own size in bytes.
 *  - Nothing changes owner: whoever allocates a buffer frees it. Pointers the host hands to a
 *    plugin stay valid for the duration of the call that handed them out unless a comment says
 *    otherwise.
 *  - Appending a field or a callback to a struct is a minor bump; anything else is a major bump.
 *    The host loads plugins of its own major and of any minor up to its own.
 *  - A plugin library exports exactly one symbol: CUBSIM_ENTRY_POINT.
 */
#ifndef CUBSIM_CUBSIM_H
#define CUBSIM_CUBSIM_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CUBSIM_ABI_MAJOR 1
#define CUBSIM_ABI_MINOR 2

#define CUBSIM_ENTRY_POINT cubsim_plugin_entry
#define CUBSIM_ENTRY_POINT_NAME "cubsim_plugin_entry"

#if defined(_WIN32)
#define CUBSIM_EXPORT __declspec(dllexport)
#else
#define CUBSIM_EXPORT __attribute__((visibility("default")))
#endif

/* ---------------------------------------------------------------- status codes */
#define CUBSIM_OK 0
#define CUBSIM_ERROR 1          /* details via last_error */
#define CUBSIM_NOT_SUPPORTED 2  /* the optional callback or feature is absent */
#define CUBSIM_BAD_ARGUMENT 3   /* ABI 1.1: an argument the call refuses (see the call) */

/* ---------------------------------------------------------------- plugin kinds */
#define CUBSIM_KIND_PHYSICS 1   /* steps the scene; provides cubsim_physics_api */
#define CUBSIM_KIND_SENSOR 2    /* cameras, microphones: produce data from the world */
#define CUBSIM_KIND_COGNITIVE 3 /* vision, speech, learning, control: read and write ports */
#define CUBSIM_KIND_EXPERIMENT 4 /* drives an experiment and reports its figures */

/* ---------------------------------------------------------------- log levels */
#define CUBSIM_LOG_DEBUG 0
#define CUBSIM_LOG_INFO 1
#define CUBSIM_LOG_WARN 2
#define CUBSIM_LOG_ERROR 3

/* ---------------------------------------------------------------- poses
 * A pose is 7 doubles: position x y z (metres) then orientation quaternion w x y z. */
#define CUBSIM_POSE_SIZE 7

/* ---------------------------------------------------------------- message types */
#define CUBSIM_MSG_VECTOR 1
#define CUBSIM_MSG_IMAGE 2
#define CUBSIM_MSG_AUDIO 3
#define CUBSIM_MSG_TEXT 4
#define CUBSIM_MSG_JOINT_STATE 5
#define CUBSIM_MSG_JOINT_COMMAND 6
#define CUBSIM_MSG_CONTACTS 7
#define CUBSIM_MSG_POSES 8

/* A vector of doubles; names is NULL or holds count field names. */
typedef struct cubsim_vector {
  uint32_t size;
  uint32_t count;
  const double* values;
  const char* const* names;
} cubsim_vector;

/* An 8-bit image, row-major, channels interleaved (1 = grey, 3 = RGB, 4 = RGBA).
 * Cameras fill the pinhole intrinsics and the camera's pose in the world at render time
 * (camera frame: x right, y down, z forward, as OpenCV); others set fx = 0. */
typedef struct cubsim_image {
  uint32_t size;
  uint32_t width;
  uint32_t height;
  uint32_t channels;
  uint32_t stride; /* bytes per row */
  const uint8_t* pixels;
  double fx, fy, cx, cy;
  double pose[CUBSIM_POSE_SIZE];
} cubsim_image;

/* A block of mono audio samples in [-1, 1]. */
typedef struct cubsim_audio {
  uint32_t size;
  uint32_t sample_rate;
  uint32_t count;
  const float* samples;
} cubsim_audio;

/* UTF-8 text, not necessarily NUL-terminated; length in bytes. */
typedef struct cubsim_text {
  uint32_t size;
  uint32_t length;
  const char* text;
} cubsim_text;

/* Joint state: SI units (radians, rad/s, N m; metres and N for prismatic joints).
 * Any of the arrays may be NULL when the publisher does not know it. */
typedef struct cubsim_joint_state {
  uint32_t size;
  uint32_t count;
  const char* const* names;
  const double* position;
  const double* velocity;
  const double* effort;
} cubsim_joint_state;

#define CUBSIM_JOINT_MODE_POSITION 0 /* value: target position; ref_speed: 0 = as fast as allowed */
#define CUBSIM_JOINT_MODE_VELOCITY 1 /* value: target velocity */
#define CUBSIM_JOINT_MODE_TORQUE 2   /* value: torque (or force) */
#define CUBSIM_JOINT_MODE_IDLE 3     /* motor off, joint free */

/* Joint command: names NULL means "the joints of the port in their order".
 * ref_speed may be NULL (no limit). */
typedef struct cubsim_joint_command {
  uint32_t size;
  uint32_t count;
  const char* const* names;
  const int32_t* modes;
  const double* values;
  const double* ref_speed;
} cubsim_joint_command;

typedef struct cubsim_contact {
  uint32_t size;
  const char* body_a; /* NULL for the ground */
  const char* body_b;
  double position[3];
  double normal[3]; /* from a to b */
  double depth;
  double normal_force; /* N, 0 when the backend does not measure it */
} cubsim_contact;

typedef struct cubsim_contacts {
  uint32_t size;
  uint32_t count;
  const cubsim_contact* contacts;
} cubsim_contacts;

/* Named world poses, 7 doubles each (see CUBSIM_POSE_SIZE). */
typedef struct cubsim_poses {
  uint32_t size;
  uint32_t count;
  const char* const* names;
  const double* poses; /* 7 * count */
} cubsim_poses;

/* The envelope a reader gets: payload points to the struct matching type. */
typedef struct cubsim_message {
  uint32_t size;
  int32_t type;
  uint64_t sequence; /* 1 for the first message on the port, then +1 per publish */
  double stamp;      /* sim time of the publish, seconds */
  const void* payload;
} cubsim_message;

/* ---------------------------------------------------------------- the scene
 * Backend-neutral description of what is in the world, built by the host from the world
 * file and the robots' URDF. Everything is in world coordinates at the initial configuration
 * (all joints at their initial position) unless said otherwise. */
#define CUBSIM_SHAPE_BOX 1      /* dims: x y z lengths */
#define CUBSIM_SHAPE_SPHERE 2   /* dims[0]: radius */
#define CUBSIM_SHAPE_CYLINDER 3 /* dims[0]: radius, dims[1]: length along local z */
#define CUBSIM_SHAPE_MESH 4     /* mesh_uri; dims: scale */

typedef struct cubsim_geom {
  uint32_t size;
  int32_t shape;
  double dims[3];
  double pose[CUBSIM_POSE_SIZE]; /* relative to the body frame */
  float rgba[4];
  int32_t collides; /* 1: collision geometry, 0: visual only */
  int32_t visible;  /* 1: drawn by cameras */
  double mu;        /* Coulomb friction; < 0 means the world's default */
  double bounce;    /* restitution 0..1; < 0 means the world's default */
  const char* mesh_uri; /* NULL unless shape is MESH */
} cubsim_geom;

typedef struct cubsim_body {
  uint32_t size;
  const char* name;  /* unique in the scene: "<robot>/<link>" for robot links, object name else */
  const char* model; /* robot or object name */
  const char* link;  /* URDF link name, or the object name */
  double pose[CUBSIM_POSE_SIZE]; /* world pose of the body frame */
  double mass;                   /* kg; 0 for a static body */
  double com[3];                 /* centre of mass in the body frame */
  double inertia[6];             /* ixx ixy ixz iyy iyz izz about the com, body-frame axes */
  int32_t is_static;             /* 1: never moves (static objects) */
  uint32_t geom_count;
  const cubsim_geom* geoms;
} cubsim_body;

#define CUBSIM_JOINT_REVOLUTE 1
#define CUBSIM_JOINT_CONTINUOUS 2
#define CUBSIM_JOINT_PRISMATIC 3
#define CUBSIM_JOINT_FIXED 4

typedef struct cubsim_joint {
  uint32_t size;
  const char* name; /* "<robot>/<joint>" */
  const char* model;
  const char* joint; /* URDF joint name */
  int32_t type;
  int32_t parent; /* body index, -1 = the world */
  int32_t child;  /* body index */
  double anchor[3]; /* world */
  double axis[3];   /* world, unit */
  int32_t has_limits;
  double lower, upper; /* rad or m */
  double effort;       /* max |torque| N m (or N); <= 0 means unlimited */
  double velocity;     /* max |speed|; <= 0 means unlimited */
  double damping, friction;
  double initial_position;
} cubsim_joint;

/* A motor of a robot part: it drives one or more scene joints together, each with a gain
 * (joint position = gain * motor position). Coupled fingers and the eyes' version and vergence
 * are motors that drive several joints. Limits are in the motor's own units (rad or m). */
typedef struct cubsim_motor {
  uint32_t size;
  const char* name;
  uint32_t drive_count;
  const int32_t* joints; /* scene joint indices */
  const double* gains;
  double lower, upper;
} cubsim_motor;

/* A named group of motors of one robot (its part map: head, torso, left_arm, …). */
typedef struct cubsim_part {
  uint32_t size;
  const char* model;
  const char* name;
  uint32_t motor_count;
  const cubsim_motor* motors; /* in the part's order */
} cubsim_part;

/* A sensor attached to a body: type is e.g. "touch", "camera", "imu". */
typedef struct cubsim_sensor {
  uint32_t size;
  const char* model;
  const char* name;
  const char* type;
  int32_t body;
  double pose[CUBSIM_POSE_SIZE]; /* relative to the body frame */
} cubsim_sensor;

/* A light, for renderers. */
typedef struct cubsim_light {
  uint32_t size;
  double position[3];
  float rgb[3];
  int32_t directional; /* 1: position is a direction towards the light */
} cubsim_light;

typedef struct cubsim_scene {
  uint32_t size;
  double gravity[3];
  double step; /* physics step, seconds */
  int32_t ground_plane; /* 1: an infinite static plane z = 0 */
  uint32_t body_count;
  const cubsim_body* bodies;
  uint32_t joint_count;
  const cubsim_joint* joints;
  uint32_t part_count;
  const cubsim_part* parts;
  uint32_t sensor_count;
  const cubsim_sensor* sensors;
  uint32_t light_count;
  const cubsim_light* lights;
} cubsim_scene;

/* ---------------------------------------------------------------- host services */
#define CUBSIM_PORT_OUT 1
#define CUBSIM_PORT_IN 2

typedef struct cubsim_host_services {
  uint32_t size;
  void* host; /* opaque; pass back as the first argument of every service */

  void (*log)(void* host, int32_t level, const char* message);

  /* Ports. open_port returns a handle >= 0, or -1 (reason logged) when the name is taken
   * with another type. Several plugins may open the same port. */
  int32_t (*open_port)(void* host, const char* name, int32_t type, int32_t direction);
  /* payload points to the struct of the port's type; the host copies it. */
  int32_t (*publish)(void* host, int32_t port, const void* payload);
  /* 1 and *out set when the port has a message, 0 when it never had one. The message stays
   * valid until the calling callback returns or the caller publishes on that port. */
  int32_t (*read)(void* host, int32_t port, const cubsim_message** out);

  /* Parameters from the world file and --set. Returns NULL when absent. Every parameter a
   * world gives must be read during configure, or the host reports it as unknown. */
  const char* (*param)(void* host, const char* name);
  /* The plugin instance's name (the world file's name), e.g. "physics" or "vision". */
  const char* (*instance_name)(void* host);

  double (*sim_time)(void* host);

  /* The plugin's own random stream, derived from the world seed and the instance name. */
  uint64_t (*random_u64)(void* host);
  double (*random_uniform)(void* host); /* [0, 1) */
  double (*random_normal)(void* host);  /* mean 0, sd 1 */

  /* Scene queries. The scene is the description the run started from; poses are the latest
   * ones the physics backend computed. */
  const cubsim_scene* (*scene)(void* host);
  int32_t (*find_body)(void* host, const char* name); /* index or -1 */
  int32_t (*body_pose)(void* host, int32_t body, double pose[CUBSIM_POSE_SIZE]);
  int32_t (*body_velocity)(void* host, int32_t body, double linear[3], double angular[3]);
  int32_t (*find_joint)(void* host, const char* name); /* index or -1 */
  int32_t (*joint_state)(void* host, int32_t joint, double* position, double* velocity,
                         double* effort);

  /* Figures for the run's report: value_json is a JSON value (number, string, object, …)
   * stored under metrics.<instance>.<key>. */
  int32_t (*report)(void* host, const char* key, const char* value_json);

  /* Folder where the plugin may write outputs (plots, CSV); exists; never NULL. */
  const char* (*output_dir)(void* host);

  /* Ask the host to end the run after the current tick (an experiment is finished, or an
   * error the plugin cannot recover from: pass a reason, which the host prints). */
  void (*request_stop)(void* host, int32_t failed, const char* reason);

  /* ---- ABI 1.1 ---- (check size before calling: a 1.0 host's table ends above) */
  /* Put an object (never a robot link) at a world pose, at rest: experiments use it to lay
   * out a scene or to put an object back under the hand. Call it from step; it takes effect
   * before the physics step of the same tick. CUBSIM_OK, CUBSIM_BAD_ARGUMENT for a robot link
   * or a pose that is not finite, CUBSIM_NOT_SUPPORTED without a physics backend. */
  int32_t (*place_body)(void* host, int32_t body, const double pose[CUBSIM_POSE_SIZE]);

  /* ---- ABI 1.2 ---- */
  /* How many consumers a port has now: the plugins that opened it for reading, plus the host
   * when it records the port (cubsim run --record saves every image port). A producer may skip
   * work nobody consumes, e.g. a camera nobody watches; ask again each step, since a hot swap
   * or another plugin can start reading. -1 for an unknown handle. */
  int32_t (*port_readers)(void* host, int32_t port);
} cubsim_host_services;

/* ---------------------------------------------------------------- physics backends */
typedef struct cubsim_physics_api {
  uint32_t size;
  /* Instantiate the scene. Called once, after configure and before start. */
  int32_t (*build)(void* self, const cubsim_scene* scene);
  int32_t (*body_pose)(void* self, int32_t body, double pose[CUBSIM_POSE_SIZE]);
  int32_t (*body_velocity)(void* self, int32_t body, double linear[3], double angular[3]);
  int32_t (*joint_state)(void* self, int32_t joint, double* position, double* velocity,
                         double* effort);
  /* Teleport a body (world editing, resets); velocities become zero. */
  int32_t (*set_body_pose)(void* self, int32_t body, const double pose[CUBSIM_POSE_SIZE]);
} cubsim_physics_api;

/* ---------------------------------------------------------------- the plugin descriptor */
/* save_state hands its bytes to this writer, as many times as it likes. */
typedef int32_t (*cubsim_write_fn)(void* sink, const void* data, uint64_t size);

typedef struct cubsim_plugin_descriptor {
  uint32_t size;
  uint32_t abi_major;
  uint32_t abi_minor;
  const char* name;
  const char* version;
  int32_t kind;
  const char* description;

  /* Returns the instance or NULL. The services table outlives the instance. */
  void* (*create)(const cubsim_host_services* host);
  int32_t (*configure)(void* self); /* read parameters, open ports */
  int32_t (*start)(void* self);
  /* Called at the plugin's rate; physics plugins every physics step (dt = the step). */
  int32_t (*step)(void* self, double sim_time, double dt);
  int32_t (*save_state)(void* self, void* sink, cubsim_write_fn write);
  int32_t (*load_state)(void* self, const uint8_t* data, uint64_t size);
  int32_t (*stop)(void* self);
  void (*destroy)(void* self);
  /* The message of the last CUBSIM_ERROR; owned by the instance; self may be NULL after a
   * failed create. */
  const char* (*last_error)(void* self);

  const cubsim_physics_api* physics; /* non-NULL exactly for CUBSIM_KIND_PHYSICS */
} cubsim_plugin_descriptor;

typedef const cubsim_plugin_descriptor* (*cubsim_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* CUBSIM_CUBSIM_H */
