/* mst_embedded.h: files built into the aerocosim binary (cmake/EmbedFiles.cmake), found by base name. */
#ifndef MST_EMBEDDED_H
#define MST_EMBEDDED_H

#include <stddef.h>

typedef struct mst_embedded_file {
    const char *name;            /* base name, e.g. "fmi2ModelDescription.xsd" */
    const unsigned char *data;
    size_t size;                 /* bytes */
} mst_embedded_file;

/* The FMI 2.0 XSD (third_party/fmi2-schema: the standard's seven schema files). */
extern const mst_embedded_file mst_fmi2_xsd[];
extern const size_t mst_fmi2_xsd_count;

#endif
