/* fmu_categories.c: the log categories every aerocosim FMU shares (a file of its own so the XML writer
 * links without the fmi2 entry points). */
#include "fmu_instance.h"

const char *const fmu_shared_categories[FMU_N_SHARED_CATS] = {"logStatusWarning", "logStatusError", "logCalls",
                                                               "logAll"};
const char *const fmu_shared_category_descriptions[FMU_N_SHARED_CATS] = {
    "Messages with status fmi2Warning (delivered even when debug logging is off)",
    "Messages with status fmi2Error or fmi2Fatal (delivered even when debug logging is off)",
    "Every fmi2 function call with its arguments",
    "All messages of every category",
};
