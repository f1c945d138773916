/* study_args: the command line of sweep and optimise (study.h), read against their rows of the
 * command table (cli.h). Apart from study.c, which the fuzz targets build without the program. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "study.h"
#include "text.h"

int cd_study_args_parse(int argc, char **argv, const char *command, int with_kind, cd_study_args *a, int *status)
{
    cd_cli_parser p;
    const char *v;
    int o, n_words = 0;
    memset(a, 0, sizeof *a);
    *status = 2;
    cd_cli_begin(&p, command, argc, argv);
    while ((o = cd_cli_next(&p, &v)) != CD_CLI_END) {
        if (o == CD_CLI_STOP) {
            *status = p.status;
            return -1;
        }
        if (o == CD_CLI_WORD) {
            if (n_words == 1 + with_kind) {
                fprintf(stderr, "cutdrive %s: unexpected argument '%s'\n", command, v);
                return -1;
            }
            if (with_kind && n_words == 0)
                a->kind = v;
            else
                a->study = v;
            n_words++;
            continue;
        }
        switch ((cd_study_option)o) {
        case CD_OPT_STUDY_OUT:
            a->out = v;
            break;
        case CD_OPT_STUDY_CASE:
            a->case_path = v; /* the study on another machine's data */
            break;
        case CD_OPT_STUDY_THREADS:
            if (cd_text_int(v, 1, 1024, &a->threads) != 0) {
                fprintf(stderr, "cutdrive %s: --threads needs 1..1024\n", command);
                return -1;
            }
            break;
        case CD_OPT_STUDY_REPLICATES:
            if (cd_text_int(v, 1, CD_MAX_REPLICATES, &a->replicates) != 0) {
                fprintf(stderr, "cutdrive %s: --replicates needs 1..%d\n", command, CD_MAX_REPLICATES);
                return -1;
            }
            break;
        case CD_OPT_STUDY_FRESH: /* sweep's only: the parser gives it to no other command */
            a->fresh = 1;
            break;
        case CD_OPT_STUDY_SHARD: /* sweep's only; read by shard.h */
            a->shard = v;
            break;
        }
    }
    if (!a->study || !a->out) {
        cd_cli_print_usage(stderr, p.cmd);
        return -1;
    }
    return 0;
}
