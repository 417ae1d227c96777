/* A stand-in for Kinova's USBCommandLayerUbuntu.so with the same C ABI and struct layouts, for tests without an arm.
 *
 * It integrates the commanded joint (and, in VELOCITY_MODE, finger) velocities like the arm's 100 Hz trajectory
 * FIFO (each ANGULAR_VELOCITY point is 10 ms of motion, at most 2000 queued), reports velocities at half scale as
 * the real GetAngularVelocity does (kinova-ros doubles them), records every call and every point received (with
 * CLOCK_MONOTONIC time; appended to the file $FAKE_KINOVA_LOG too, as "call T NAME" and "point T TYPE HANDMODE
 * A1..A7 F1..F3" lines, for tests in another process), and injects faults set by FakeKinova_SetFaults() or the
 * FAKE_KINOVA_FAULTS environment variable:
 *   "init1015=N"   the first N InitAPI calls fail with ERROR_NO_DEVICE_FOUND (the intermittent 1015 at start)
 *   "start1015=N"  the first N GetDevices calls find no device (result ERROR_NO_DEVICE_FOUND)
 *   "nodevice=1"   GetDevices never finds a device
 *   "comm1022=K"   from the K-th SendAdvanceTrajectory on, every arm call fails with ERROR_COMM_TIMEOUT until
 *                  InitAPI runs again (after the first "reinitfail=M" InitAPI calls, which fail with 1015)
 *   "retract=R"    GetQuickStatus reports RetractType R (3 = RETRACT_STANDBY, 6 = NOT_INITIALIZED) until MoveHome,
 *                  which puts the arm at Kinova's home, READY_STANDBY (1); the default is NORMAL_STANDBY (5)
 * and, at any time from another process: SIGUSR1 unplugs the USB cable (every arm call fails with 1022, InitAPI
 * with 1015), SIGUSR2 plugs it back in.
 * Build: gcc -shared -fPIC -o USBCommandLayerUbuntu.so fake_kinova_sdk.c -lm
 */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define NO_ERROR_KINOVA 1
#define ERROR_NO_DEVICE_FOUND 1015
#define ERROR_COMM_TIMEOUT 1022
#define ERROR_API_NOT_INITIALIZED 2101
#define ANGULAR_VELOCITY 8
#define VELOCITY_MODE 2
#define RETRACT_TYPE_READY_STANDBY 1
#define RETRACT_TYPE_NORMAL_STANDBY 5
#define FIFO_POINTS 2000
#define POINT_DURATION 0.01
#define MAX_RECORDS 20000
#define AXES 10                /* 7 actuators then 3 fingers in a FIFO entry */
#define FINGER_TRAVEL 7000.0   /* [ticks] the fingers' mechanical range */
#define REPORTED_VELOCITY_SCALE 0.5 /* GetAngularVelocity reports half the real speed */

typedef struct { float Actuator1, Actuator2, Actuator3, Actuator4, Actuator5, Actuator6, Actuator7; } AngularInfo;
typedef struct { float Finger1, Finger2, Finger3; } FingersPosition;
typedef struct { float X, Y, Z, ThetaX, ThetaY, ThetaZ; } CartesianInfo;
typedef struct { AngularInfo Actuators; FingersPosition Fingers; } AngularPosition;
typedef struct {
    int Type; float Delay; CartesianInfo CartesianPosition; AngularInfo Actuators; int HandMode;
    FingersPosition Fingers;
} UserPosition;
typedef struct { float p[9]; } Limitation;
typedef struct { UserPosition Position; int LimitationsActive; int SynchroType; Limitation Limitations; } TrajectoryPoint;
typedef struct {
    char SerialNumber[20]; char Model[20]; int VersionMajor, VersionMinor, VersionRelease, DeviceType, DeviceID;
} KinovaDevice;
typedef struct {
    unsigned char Finger1Status, Finger2Status, Finger3Status, RetractType, RetractComplexity, ControlEnableStatus,
        ControlActiveModule, ControlFrameType, CartesianFaultState, ForceControlStatus, CurrentLimitationStatus,
        RobotType, RobotEdition, TorqueSensorsStatus;
} QuickStatus;
typedef struct { float values[15]; } SensorsInfo;

static const double HOME[7] = {275.29, 167.58, 57.41, 240.83, 82.84, 75.82, 0.0}; /* [deg] Kinova's home */

static struct {
    int initialised, control, active, inits;
    double axes[AXES], velocity[AXES]; /* [deg], [deg/s] actuators; [ticks], [ticks/s] fingers */
    int fifo;                          /* queued points */
    double head_played;                /* [s] of the first queued point already played */
    double fifo_velocity[FIFO_POINTS][AXES];
    double last_update;                /* [s] monotonic */
    double moved_until;                /* [s] end of the last motion played */
    int max_fifo;
    int sends, get_devices_calls;
    int fault_init1015, fault_start1015, fault_nodevice, fault_comm1022, fault_reinitfail, retract_type, comm_down;
    char calls[8192];
    TrajectoryPoint records[MAX_RECORDS];
    double record_times[MAX_RECORDS];
    int nrecords;
    int parsed_env;
    FILE *log;
} S = {.axes = {275.29, 167.58, 57.41, 240.83, 82.84, 75.82}, .retract_type = RETRACT_TYPE_NORMAL_STANDBY};

static volatile sig_atomic_t unplugged; /* set by SIGUSR1, cleared by SIGUSR2 */

static void on_signal(int signum) { unplugged = signum == SIGUSR1; }

__attribute__((constructor)) static void install_cable_signals(void) {
    signal(SIGUSR1, on_signal);
    signal(SIGUSR2, on_signal);
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void log_call(const char *name) {
    if (strlen(S.calls) + strlen(name) + 2 < sizeof S.calls) { strcat(S.calls, name); strcat(S.calls, ","); }
    if (S.log) { fprintf(S.log, "call %.6f %s\n", now(), name); fflush(S.log); }
}

int FakeKinova_SetFaults(const char *spec) {
    S.parsed_env = 1; /* faults set by the test replace those of the environment */
    S.fault_init1015 = S.fault_start1015 = S.fault_nodevice = S.fault_comm1022 = S.fault_reinitfail = S.comm_down = 0;
    S.retract_type = RETRACT_TYPE_NORMAL_STANDBY;
    if (!spec) return 0;
    const char *names[] = {"init1015=", "start1015=", "nodevice=", "comm1022=", "reinitfail=", "retract="};
    int *slots[] = {&S.fault_init1015, &S.fault_start1015, &S.fault_nodevice, &S.fault_comm1022, &S.fault_reinitfail,
                    &S.retract_type};
    for (int i = 0; i < 6; i++) {
        const char *at = strstr(spec, names[i]);
        if (at) *slots[i] = atoi(at + strlen(names[i]));
    }
    return 1;
}

static void parse_env_once(void) {
    if (S.parsed_env) return;
    S.parsed_env = 1;
    FakeKinova_SetFaults(getenv("FAKE_KINOVA_FAULTS"));
    const char *path = getenv("FAKE_KINOVA_LOG");
    if (path && *path) S.log = fopen(path, "a");
}

/* Play the FIFO forward to the present: each point moves the joints (and fingers) for 10 ms at its velocity. */
static void advance(void) {
    double t = now();
    if (S.last_update == 0.0) S.last_update = t;
    double elapsed = t - S.last_update;
    while (elapsed > 0.0 && S.fifo > 0) {
        double dt = fmin(elapsed, POINT_DURATION - S.head_played);
        for (int j = 0; j < AXES; j++) { S.velocity[j] = S.fifo_velocity[0][j]; S.axes[j] += S.velocity[j] * dt; }
        for (int f = 7; f < AXES; f++) S.axes[f] = fmin(fmax(S.axes[f], 0.0), FINGER_TRAVEL);
        elapsed -= dt;
        S.head_played += dt;
        S.moved_until = t - elapsed;
        if (S.head_played >= POINT_DURATION - 1e-9) { /* this point's 10 ms are played: the next one starts */
            S.head_played = 0.0;
            S.fifo--;
            memmove(S.fifo_velocity[0], S.fifo_velocity[1], sizeof(S.fifo_velocity[0]) * S.fifo);
        }
    }
    /* like the arm's encoder velocity: the FIFO running dry for less than a point is no stop yet */
    if (S.fifo == 0 && t - S.moved_until > POINT_DURATION) memset(S.velocity, 0, sizeof S.velocity);
    S.last_update = t;
}

static int arm_ready(void) {
    if (unplugged) S.comm_down = 1;
    if (!S.initialised) return ERROR_API_NOT_INITIALIZED;
    if (S.comm_down) return ERROR_COMM_TIMEOUT;
    return NO_ERROR_KINOVA;
}

int InitAPI(void) {
    parse_env_once();
    log_call("InitAPI");
    S.inits++;
    if (unplugged) return ERROR_NO_DEVICE_FOUND;
    if (S.fault_init1015 > 0) { S.fault_init1015--; return ERROR_NO_DEVICE_FOUND; }
    if (S.comm_down && S.fault_reinitfail > 0) { S.fault_reinitfail--; return ERROR_NO_DEVICE_FOUND; }
    S.comm_down = 0;
    S.initialised = 1;
    return NO_ERROR_KINOVA;
}
int CloseAPI(void) { log_call("CloseAPI"); S.initialised = S.control = S.active = 0; return NO_ERROR_KINOVA; }
int RefresDevicesList(void) { log_call("RefresDevicesList"); return S.initialised ? NO_ERROR_KINOVA : ERROR_API_NOT_INITIALIZED; }

int GetDevices(KinovaDevice devices[20], int *result) {
    log_call("GetDevices");
    S.get_devices_calls++;
    if (!S.initialised) { *result = ERROR_API_NOT_INITIALIZED; return 0; }
    if (S.fault_nodevice || S.fault_start1015 > 0) {
        if (S.fault_start1015 > 0) S.fault_start1015--;
        *result = ERROR_NO_DEVICE_FOUND;
        return 0;
    }
    memset(devices, 0, sizeof(KinovaDevice));
    strcpy(devices[0].SerialNumber, "PJ00900006161250001");
    strcpy(devices[0].Model, "JACO2_6DOF");
    devices[0].VersionMajor = 6; devices[0].VersionMinor = 2; devices[0].VersionRelease = 5;
    *result = NO_ERROR_KINOVA;
    return 1;
}
int SetActiveDevice(KinovaDevice device) {
    log_call("SetActiveDevice");
    if (!S.initialised) return ERROR_API_NOT_INITIALIZED;
    S.active = strcmp(device.SerialNumber, "PJ00900006161250001") == 0;
    return S.active ? NO_ERROR_KINOVA : ERROR_NO_DEVICE_FOUND;
}
int StartControlAPI(void) { log_call("StartControlAPI"); int r = arm_ready(); if (r == 1) S.control = 1; return r; }
int StopControlAPI(void) { log_call("StopControlAPI"); S.control = 0; return arm_ready(); }
int SetAngularControl(void) { log_call("SetAngularControl"); return arm_ready(); }
int SetCartesianControl(void) { log_call("SetCartesianControl"); return arm_ready(); }
int InitFingers(void) { log_call("InitFingers"); return arm_ready(); }
int MoveHome(void) {
    log_call("MoveHome");
    int r = arm_ready();
    if (r != NO_ERROR_KINOVA) return r;
    S.fifo = 0;
    S.head_played = 0.0;
    memcpy(S.axes, HOME, sizeof HOME);
    S.retract_type = RETRACT_TYPE_READY_STANDBY;
    return NO_ERROR_KINOVA;
}
int EraseAllTrajectories(void) {
    log_call("EraseAllTrajectories");
    int r = arm_ready();
    if (r == NO_ERROR_KINOVA) { S.fifo = 0; S.head_played = 0.0; }
    return r;
}

static int get_info(AngularPosition *out, int what) {
    int r = arm_ready();
    if (r != NO_ERROR_KINOVA) return r;
    advance();
    float *a = &out->Actuators.Actuator1, *f = &out->Fingers.Finger1;
    for (int j = 0; j < 7; j++)
        a[j] = (float)(what == 0 ? S.axes[j] : what == 1 ? REPORTED_VELOCITY_SCALE * S.velocity[j] : 0.5 * (j + 1));
    for (int j = 0; j < 3; j++) f[j] = what == 1 ? 0.0f : (float)S.axes[7 + j];
    return NO_ERROR_KINOVA;
}
int GetAngularPosition(AngularPosition *p) { return get_info(p, 0); }
int GetAngularVelocity(AngularPosition *p) { return get_info(p, 1); }
int GetAngularForce(AngularPosition *p) { return get_info(p, 2); }
int GetAngularCurrent(AngularPosition *p) { return get_info(p, 2); }
int GetQuickStatus(QuickStatus *q) {
    log_call("GetQuickStatus");
    memset(q, 0, sizeof *q);
    int r = arm_ready();
    if (r == NO_ERROR_KINOVA) { q->RetractType = (unsigned char)S.retract_type; q->RobotType = 3; }
    return r;
}
int GetSensorsInfo(SensorsInfo *s) { memset(s, 0, sizeof *s); s->values[0] = 24.0f; return arm_ready(); }

static void log_point(const TrajectoryPoint *p, double t) {
    if (!S.log) return;
    const float *a = &p->Position.Actuators.Actuator1, *f = &p->Position.Fingers.Finger1;
    fprintf(S.log, "point %.6f %d %d", t, p->Position.Type, p->Position.HandMode);
    for (int j = 0; j < 7; j++) fprintf(S.log, " %.6g", a[j]);
    for (int j = 0; j < 3; j++) fprintf(S.log, " %.6g", f[j]);
    fputc('\n', S.log);
    fflush(S.log);
}

static int receive(TrajectoryPoint point) {
    S.sends++;
    if (S.fault_comm1022 > 0 && S.sends >= S.fault_comm1022) { S.comm_down = 1; S.fault_comm1022 = 0; }
    int r = arm_ready();
    if (r != NO_ERROR_KINOVA) return r;
    if (!S.control) return ERROR_API_NOT_INITIALIZED;
    advance();
    double t = now();
    if (S.nrecords < MAX_RECORDS) { S.records[S.nrecords] = point; S.record_times[S.nrecords++] = t; }
    log_point(&point, t);
    if (point.Position.Type == ANGULAR_VELOCITY && S.fifo < FIFO_POINTS) {
        float *v = &point.Position.Actuators.Actuator1, *fv = &point.Position.Fingers.Finger1;
        for (int j = 0; j < 7; j++) S.fifo_velocity[S.fifo][j] = v[j];
        /* only VELOCITY_MODE moves the fingers in a velocity stream; other hand modes leave them still */
        for (int j = 0; j < 3; j++)
            S.fifo_velocity[S.fifo][7 + j] = point.Position.HandMode == VELOCITY_MODE ? fv[j] : 0.0;
        S.fifo++;
        if (S.fifo > S.max_fifo) S.max_fifo = S.fifo;
    }
    return NO_ERROR_KINOVA;
}
int SendAdvanceTrajectory(TrajectoryPoint point) { return receive(point); }
int SendBasicTrajectory(TrajectoryPoint point) { return receive(point); }

/* ---- test access ---- */
int FakeKinova_RecordCount(void) { return S.nrecords; }
int FakeKinova_Record(int i, TrajectoryPoint *point, double *time) {
    if (i < 0 || i >= S.nrecords) return 0;
    *point = S.records[i]; *time = S.record_times[i];
    return 1;
}
const char *FakeKinova_Calls(void) { return S.calls; }
int FakeKinova_SendCount(void) { return S.sends; }
int FakeKinova_MaxFifo(void) { return S.max_fifo; }
void FakeKinova_SetAngles(const double degrees[7]) { memcpy(S.axes, degrees, 7 * sizeof(double)); }
void FakeKinova_GetAngles(double degrees[7]) { advance(); memcpy(degrees, S.axes, 7 * sizeof(double)); }
void FakeKinova_GetFingers(double ticks[3]) { advance(); memcpy(ticks, S.axes + 7, 3 * sizeof(double)); }
void FakeKinova_SetFingers(const double ticks[3]) { memcpy(S.axes + 7, ticks, 3 * sizeof(double)); }
int FakeKinova_SizeOf(const char *name) {
    const char *names[] = {"AngularInfo", "FingersPosition", "CartesianInfo", "AngularPosition", "UserPosition",
                           "Limitation", "TrajectoryPoint", "KinovaDevice", "QuickStatus", "SensorsInfo"};
    const int sizes[] = {sizeof(AngularInfo), sizeof(FingersPosition), sizeof(CartesianInfo), sizeof(AngularPosition),
                         sizeof(UserPosition), sizeof(Limitation), sizeof(TrajectoryPoint), sizeof(KinovaDevice),
                         sizeof(QuickStatus), sizeof(SensorsInfo)};
    for (int i = 0; i < 10; i++) if (strcmp(name, names[i]) == 0) return sizes[i];
    return -1;
}
