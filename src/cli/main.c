/* main.c: `tensegrity COMMAND ...` - the command table. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "linalg.h"

int cmd_check(int argc, char **argv);
void cmd_check_usage(void);
int cmd_fab(int argc, char **argv);
void cmd_fab_usage(void);
int cmd_connect(int argc, char **argv);
void cmd_connect_usage(void);
int cmd_design(int argc, char **argv);
void cmd_design_usage(void);
int cmd_gen(int argc, char **argv);
void cmd_gen_usage(void);
int cmd_formfind(int argc, char **argv);
void cmd_formfind_usage(void);
int cmd_simplify(int argc, char **argv);
void cmd_simplify_usage(void);
int cmd_balance(int argc, char **argv);
void cmd_balance_usage(void);
int cmd_constrain(int argc, char **argv);
void cmd_constrain_usage(void);
int cmd_truss(int argc, char **argv);
void cmd_truss_usage(void);
int cmd_support(int argc, char **argv);
void cmd_support_usage(void);
int cmd_simulate(int argc, char **argv);
void cmd_simulate_usage(void);

static const cli_cmd commands[] = {
    {"check", "test stability (first-order LP, Roth-Whiteley, prestress, super)", cmd_check,
     cmd_check_usage},
    {"fab", "fabrication plan: holes, angles, cut lengths, labels, hazards, BOM", cmd_fab,
     cmd_fab_usage},
    {"connect", "find an initial strut/cable connectivity from a mesh or point cloud (Sec. 5.1)",
     cmd_connect, cmd_connect_usage},
    {"design", "the whole pipeline: connect, form-find (with revision), simplify (Sec. 4)",
     cmd_design, cmd_design_usage},
    {"gen", "generate a classic structure (prism, icosahedron), a truss bridge or a random one",
     cmd_gen, cmd_gen_usage},
    {"formfind", "move the nodes until the structure is first-order rigid (Sec. 5.3)", cmd_formfind,
     cmd_formfind_usage},
    {"simplify", "remove redundant cables, keeping the structure stable (Sec. 5.5)", cmd_simplify,
     cmd_simplify_usage},
    {"balance", "raise the smallest cable tension by moving nodes a little, keeping stability",
     cmd_balance, cmd_balance_usage},
    {"constrain", "geometric constraints on a stable structure, keeping it stable (Sec. 5.4)",
     cmd_constrain, cmd_constrain_usage},
    {"truss", "cables that let a truss's struts carry compression only (Sec. 6.2)", cmd_truss,
     cmd_truss_usage},
    {"support", "struts and cables that hold rigid objects in mid-air (Sec. 6.2)", cmd_support,
     cmd_support_usage},
    {"simulate", "physical simulation: a random load and a drop (Sec. 6.1, PBD)", cmd_simulate,
     cmd_simulate_usage},
};

static void usage(void)
{
    puts("usage: tensegrity COMMAND [options]\n\ncommands:");
    for (size_t k = 0; k < sizeof commands / sizeof commands[0]; k++)
        printf("  %-10s %s\n", commands[k].name, commands[k].summary);
    puts("\n`tensegrity help COMMAND` shows a command's options.\n"
         "Exit codes: 0 success, 1 the answer is no (unstable, hazards, ...), 2 invalid input,\n"
         "130 interrupted.");
}

int main(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        usage();
        return argc < 2 ? EXIT_BAD : 0;
    }
    if (!strcmp(argv[1], "help")) {
        for (size_t k = 0; argc > 2 && k < sizeof commands / sizeof commands[0]; k++)
            if (!strcmp(argv[2], commands[k].name)) {
                commands[k].usage();
                return 0;
            }
        usage();
        return 0;
    }
    cli_install_signals();
    /* One BLAS thread unless the user says otherwise (OpenBLAS reads these itself): the
     * matrices here are small (3n <= 720 at the paper's largest input), and OpenBLAS's
     * workers spin on the other core. With that core busy (another job, a parallel build)
     * the spinning made the design of examples/arch.obj's final check take 0.26-1.32 s
     * instead of 0.02 s, in 3 of 5 runs; single-threaded, 0.01-0.02 s in all. */
    if (!getenv("OPENBLAS_NUM_THREADS") && !getenv("OMP_NUM_THREADS")) tg_la_set_threads(1);
    for (size_t k = 0; k < sizeof commands / sizeof commands[0]; k++) {
        if (!strcmp(argv[1], commands[k].name)) {
            for (int i = 2; i < argc; i++)
                if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
                    commands[k].usage();
                    return 0;
                }
            return commands[k].run(argc - 1, argv + 1);
        }
    }
    cli_error("unknown command '%s' (try tensegrity --help)", argv[1]);
    return EXIT_BAD;
}
