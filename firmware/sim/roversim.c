/* roversim: runs the real roverscan firmware ELFs in simavr with the rover around them.
 *
 *   roversim drive ELF --link PATH [--trace FILE] [--speed F] [--duration S] [--paint-stack ADDR]
 *   roversim uwb ELF --link PATH [--peer-link PATH] [--distance-m D] [--trace FILE] [--speed F] ...
 *
 * drive: one UNO whose UART is the serial device PATH, motor PWM and direction read from its
 *        timer and port registers, encoder edges injected from a motor-and-wheel model (closed loop).
 * uwb:   two Nanos, each with a DW1000 behaviour model on its SPI bus, in the same simulated air at
 *        a distance D: PATH is the first board's serial device, the peer's is --peer-link.
 * --speed F paces simulated time to F x real time (1 = real time, 0 = as fast as possible).
 * stdin takes control lines: "load LEFT_MPS RIGHT_MPS", "distance METRES", "quit"; its end quits too.
 * On exit a JSON summary line goes to stdout. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <sim_avr.h>

#include "drive_model.h"
#if ROVERSIM_UWB
#include "dw1000_model.h"
#else
typedef struct { double distance_m; unsigned long long frames_sent; } air_t;
#endif
#include "sim_board.h"

#define MODEL_STEP_CYCLES 1600ULL /* 100 us at 16 MHz */
#define IO_EVERY_STEPS 5          /* pty, stdin and pacing every 0.5 ms of simulated time */

static volatile sig_atomic_t stop_requested;
static void on_signal(int signum) { stop_requested = 1; }

typedef struct {
    const char *mode;
    const char *elf;
    const char *link;
    const char *peer_link;
    const char *trace_path;
    double speed;
    double duration_s;
    double distance_m;
    unsigned paint_from;
} options_t;

static void usage(void)
{
    fprintf(stderr, "usage: roversim drive|uwb ELF --link PATH [--peer-link PATH] [--trace FILE] [--speed F]\n"
                    "                [--duration S] [--distance-m D] [--paint-stack ADDR]\n");
    exit(2);
}

static options_t parse_options(int argc, char **argv)
{
    options_t o = {0};
    o.speed = 1.0;
    o.distance_m = 3.0;
    if (argc < 3) usage();
    o.mode = argv[1];
    o.elf = argv[2];
    for (int i = 3; i < argc; ++i) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (v == NULL) usage();
        if (!strcmp(a, "--link")) o.link = v;
        else if (!strcmp(a, "--peer-link")) o.peer_link = v;
        else if (!strcmp(a, "--trace")) o.trace_path = v;
        else if (!strcmp(a, "--speed")) o.speed = atof(v);
        else if (!strcmp(a, "--duration")) o.duration_s = atof(v);
        else if (!strcmp(a, "--distance-m")) o.distance_m = atof(v);
        else if (!strcmp(a, "--paint-stack")) o.paint_from = (unsigned)strtoul(v, NULL, 0);
        else usage();
        ++i;
    }
    if (strcmp(o.mode, "drive") && strcmp(o.mode, "uwb")) usage();
    return o;
}

static double wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static void pace(double sim_s, double speed, double wall_start)
{
    if (speed <= 0.0) return;
    double ahead = sim_s / speed - (wall_s() - wall_start);
    if (ahead > 0.0005) {
        struct timespec ts = {(time_t)ahead, (long)((ahead - (time_t)ahead) * 1e9)};
        nanosleep(&ts, NULL);
    }
}

/* Control lines on stdin; returns 0 when "quit" was read or stdin reached its end (the process
 * that started the harness is gone: a harness left running would hold its pty and a core). */
static int read_control(drive_model_t *drive, air_t *air)
{
    static char line[256];
    static size_t used;
    char chunk[128];
    ssize_t n = read(STDIN_FILENO, chunk, sizeof(chunk));
    if (n == 0) return 0;
    for (ssize_t i = 0; i < n; ++i) {
        if (chunk[i] != '\n') {
            if (used < sizeof(line) - 1) line[used++] = chunk[i];
            continue;
        }
        line[used] = 0;
        used = 0;
        double a, b;
        if (!strncmp(line, "quit", 4)) return 0;
        if (drive != NULL && sscanf(line, "load %lf %lf", &a, &b) == 2) {
            drive->left.load_mps = a;
            drive->right.load_mps = b;
        } else if (air != NULL && sscanf(line, "distance %lf", &a) == 1) {
            air->distance_m = a;
        }
    }
    return 1;
}

static int run_step(sim_board_t *board, uint64_t until_cycle)
{
    while (board->avr->cycle < until_cycle) {
        int state = avr_run(board->avr);
        if (state == cpu_Done || state == cpu_Crashed) {
            fprintf(stderr, "roversim: firmware stopped (state %d) at %.6f s\n", state, sim_board_time_s(board));
            return 0;
        }
    }
    return 1;
}

int main(int argc, char **argv)
{
    options_t o = parse_options(argc, argv);
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    signal(SIGPIPE, SIG_IGN);
    fcntl(STDIN_FILENO, F_SETFL, fcntl(STDIN_FILENO, F_GETFL) | O_NONBLOCK);
    FILE *trace = NULL;
    if (o.trace_path != NULL && (trace = fopen(o.trace_path, "w")) == NULL) {
        fprintf(stderr, "roversim: cannot write trace %s: %s\n", o.trace_path, strerror(errno));
        return 2;
    }
    int is_drive = !strcmp(o.mode, "drive");
    int board_count = is_drive ? 1 : 2;
    static sim_board_t boards[2];
    static drive_model_t drive;
    static air_t air;
#if ROVERSIM_UWB
    static dw1000_model_t radios[2];
#endif
    for (int b = 0; b < board_count; ++b) {
        sim_board_open(&boards[b], o.elf, b == 0 ? o.link : o.peer_link);
        sim_board_paint_stack(&boards[b], (uint16_t)o.paint_from);
    }
    if (is_drive) {
        drive_model_init(&drive, &boards[0], trace);
    } else {
#if ROVERSIM_UWB
        air_init(&air, o.distance_m, trace);
        for (int b = 0; b < board_count; ++b) dw1000_model_attach(&radios[b], &air, &boards[b], b);
#else
        fprintf(stderr, "roversim: built without the DW1000 model\n");
        return 2;
#endif
    }
    printf("{\"pty\": \"%s\"", boards[0].pty_name);
    if (board_count > 1) printf(", \"peer_pty\": \"%s\"", boards[1].pty_name);
    printf("}\n");
    fflush(stdout);

    double wall_start = wall_s();
    uint64_t steps = 0;
    int running = 1;
    while (running && !stop_requested) {
        uint64_t until = boards[0].avr->cycle + MODEL_STEP_CYCLES;
        for (int b = 0; b < board_count && running; ++b) running = run_step(&boards[b], until);
        if (is_drive) {
            drive_model_step(&drive, MODEL_STEP_CYCLES / (double)boards[0].avr->frequency);
        } else {
#if ROVERSIM_UWB
            air_step(&air, sim_board_time_s(&boards[0]));
#endif
        }
        if (++steps % IO_EVERY_STEPS == 0) {
            for (int b = 0; b < board_count; ++b) sim_board_pump_uart(&boards[b]);
            if (!read_control(is_drive ? &drive : NULL, is_drive ? NULL : &air)) running = 0;
            double now = sim_board_time_s(&boards[0]);
            if (o.duration_s > 0.0 && now >= o.duration_s) running = 0;
            pace(now, o.speed, wall_start);
            if (is_drive) drive.wall_s = wall_s(); /* trace lines carry the host clock: latencies vs. the host */
        }
    }
    if (trace != NULL) fclose(trace);
    printf("{\"sim_s\": %.6f, \"wall_s\": %.3f, \"stack_headroom_bytes\": %d", sim_board_time_s(&boards[0]),
           wall_s() - wall_start, sim_board_stack_headroom(&boards[0]));
    if (is_drive) {
        printf(", \"left_injected_ticks\": %lld, \"right_injected_ticks\": %lld, \"probe_toggles\": %llu",
               (long long)drive.left.injected_ticks, (long long)drive.right.injected_ticks,
               (unsigned long long)drive.probe_toggles);
    } else {
        printf(", \"peer_stack_headroom_bytes\": %d, \"frames_on_air\": %llu", sim_board_stack_headroom(&boards[1]),
               (unsigned long long)air.frames_sent);
    }
    printf(", \"bytes_to_board\": %llu, \"bytes_from_board\": %llu}\n", (unsigned long long)boards[0].bytes_to_board,
           (unsigned long long)boards[0].bytes_from_board);
    if (o.link != NULL) unlink(o.link);
    if (o.peer_link != NULL && board_count > 1) unlink(o.peer_link);
    return 0;
}
