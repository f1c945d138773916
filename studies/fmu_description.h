/* fmu_description: modelDescription.xml of a case's FMU (FMI 2.0, co-simulation), from the
 * variable list the slave serves (fmu/fmu_variables.h). */
#ifndef CUTDRIVE_FMU_DESCRIPTION_H
#define CUTDRIVE_FMU_DESCRIPTION_H

#include <stdio.h>

#include "cutdrive.h"
#include "fmu_variables.h"

/* Writes the model description of case c to f: the variables with listed[vr] set (the
 * exporter's selection), model_id as the modelIdentifier, guid (fmu_guid), and what the case
 * is in words (source). 0, or -1 on a write error. */
int fmu_write_description(FILE *f, cd_case *c, const fmu_vars *vs, const unsigned char *listed, const char *model_id,
                          const char *guid, const char *source);

#endif
