/*
 * A plain C host for a compiled control law (no FMI importer): what a rig's real-time target runs.
 *
 * Compile it with the law's sources as the FMU carries them (sources/ of the .fmu):
 *
 *   cc -std=c99 -O2 -I sources law_host.c sources/nntsm.c sources/sliding.c sources/table_model.c -lm
 *
 * and drive it on stdin, one command a line:
 *
 *   set NAME VALUE          a parameter (the FMU's name, e.g. eta or T_bar[1,2]) or an input
 *   step H U1 ... Un        set the n inputs (value-reference order), print every output
 *                           (value-reference order, %.17g), then advance the law by H seconds
 *
 * It calls the law through model_api.h only, the interface the FMI wrappers use too; the model's
 * memory is one static block, so nothing is allocated once it runs.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model_api.h"
#include "model_config.h"

static const char *const NAMES[MODEL_N_VARS] = MODEL_NAMES;
static const unsigned char KINDS[MODEL_N_VARS] = MODEL_KINDS;
static double memory[4096]; /* the ModelData, aligned for doubles */

static int find(const char *name) {
    for (int vr = 1; vr < MODEL_N_VARS; vr++)
        if (strcmp(NAMES[vr], name) == 0) return vr;
    return -1;
}

int main(void) {
    char line[4096], msg[256];
    if (model_data_size() > sizeof(memory)) {
        fprintf(stderr, "law_host: the model needs %zu bytes, the host has %zu\n", model_data_size(), sizeof(memory));
        return 2;
    }
    ModelData *m = (ModelData *)memory;
    model_set_start_values(m);
    for (long n = 1; fgets(line, sizeof(line), stdin); n++) {
        char name[256];
        double value, h;
        int used;
        if (sscanf(line, "set %255s %lf", name, &value) == 2) {
            int vr = find(name);
            if (vr < 0 || model_set_real(m, (unsigned)vr, value)) {
                fprintf(stderr, "law_host: line %ld: no parameter or input %s\n", n, name);
                return 2;
            }
        } else if (sscanf(line, "step %lf%n", &h, &used) == 1) {
            const char *p = line + used;
            for (int vr = 1; vr < MODEL_N_VARS; vr++) {
                if (KINDS[vr] != VAR_INPUT) continue;
                int k;
                if (sscanf(p, "%lf%n", &value, &k) != 1) {
                    fprintf(stderr, "law_host: line %ld: missing the value of input %s\n", n, NAMES[vr]);
                    return 2;
                }
                model_set_real(m, (unsigned)vr, value);
                p += k;
            }
            if (model_validate(m, msg, sizeof(msg))) {
                fprintf(stderr, "law_host: line %ld: %s\n", n, msg);
                return 1;
            }
            const char *sep = "";
            for (int vr = 1; vr < MODEL_N_VARS; vr++) {
                if (KINDS[vr] != VAR_OUTPUT) continue;
                model_get_real(m, (unsigned)vr, &value);
                printf("%s%.17g", sep, value);
                sep = " ";
            }
            printf("\n");
            model_step(m, h);
        } else if (line[0] != '\n' && line[0] != '#') {
            fprintf(stderr, "law_host: line %ld: expected 'set NAME VALUE' or 'step H U1 ... Un'\n", n);
            return 2;
        }
    }
    return 0;
}
