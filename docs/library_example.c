/* Driving the cutdrive model from another program through the shared library (libcutdrive.so,
 * header core/cutdrive.h): load a case, read its state layout, evaluate the right-hand side,
 * run it. Build against an installed copy (cmake --install build --prefix P):
 *   PKG_CONFIG_PATH=P/lib/pkgconfig cc docs/library_example.c $(pkg-config --cflags --libs cutdrive)
 * or against the build tree: cc -Icore docs/library_example.c -Lbuild -lcutdrive -Wl,-rpath,build
 * The test suite does both (tests/tests.cmake, tests/install_check.sh). */
#include <stdio.h>
#include <stdlib.h>

#include "cutdrive.h"

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "data/r130/cutting.ini";
    const char *overrides[] = {"run.duration_s=3.0", "rock.rc=40"};
    char err[1024];
    cd_summary s;
    cd_case *c = cd_case_load(path, 2, overrides, err, sizeof err);
    double *y, *ydot;
    int n;
    if (!c) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    n = cd_case_n_states(c);
    printf("%d states:", n);
    for (int i = 0; i < n; i++)
        printf(" %s[%s]", cd_case_state_name(c, i), cd_case_state_unit(c, i));
    printf("\n");
    y = malloc((size_t)n * sizeof *y);
    ydot = malloc((size_t)n * sizeof *ydot);
    cd_case_initial_state(c, y);
    if (cd_case_rhs(c, 0.0, y, ydot) != 0)
        return 1;
    {
        int k = cd_case_find_state(c, "psi_sd");
        if (k < 0)
            return 1;
        printf("at rest, t = 0: d(psi_sd)/dt = %g Wb/s (the inverter's 80 V at switch-on)\n", ydot[k]);
    }
    if (cd_case_run(c, NULL, &s, err, sizeof err) != CD_OK) {
        fprintf(stderr, "run failed: %s\n", err);
        return 1;
    }
    printf("mean motor torque %.1f N m, specific energy %.2f kWh/m3, %ld steps\n", s.mean_motor_torque_Nm,
           s.specific_energy_kWh_m3, s.steps);
    free(y);
    free(ydot);
    cd_case_destroy(c);
    return 0;
}
