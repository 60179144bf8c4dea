/* sizeof of every struct of janus.h, one "name size" a line, in the order of
 * sizes.f90; capi/tests/ffi.rs compares the two outputs. */
#include <stdio.h>

#include "janus.h"

int main(void) {
    printf("janus_gmres_params %zu\n", sizeof(janus_gmres_params));
    printf("janus_gmres_info %zu\n", sizeof(janus_gmres_info));
    printf("janus_params %zu\n", sizeof(janus_params));
    printf("janus_options %zu\n", sizeof(janus_options));
    printf("janus_step_report %zu\n", sizeof(janus_step_report));
    printf("janus_diagnostics %zu\n", sizeof(janus_diagnostics));
    return 0;
}
