/* cmd_version: `cutdrive version` — the version and the build id (a hash of the sources). */
#include <stdio.h>

#include "cli.h"
#include "commands.h"
#include "cutdrive.h"

int cd_cmd_version(int argc, char **argv)
{
    cd_cli_parser p;
    const char *v;
    int o;
    cd_cli_begin(&p, "version", argc, argv);
    while ((o = cd_cli_next(&p, &v)) != CD_CLI_END) {
        if (o == CD_CLI_STOP)
            return p.status;
        fprintf(stderr, "cutdrive version: unexpected argument '%s'\n", v); /* it has no options: a word */
        return 2;
    }
    printf("cutdrive %s (build %s)\n", cd_version(), cd_build_id());
    return 0;
}
