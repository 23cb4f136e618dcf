/* mst_xsd.h: validation of a modelDescription.xml against the FMI 2.0 XSD built into aerocosim.
 *
 * The standard's seven schema files (third_party/fmi2-schema) are compiled into the binary, so
 * `aerocosim check` validates on any machine, with no schema path and no network: libxml2 parses the
 * schema from memory and its xs:include's are answered from the same table (any other external resource
 * is refused). Every violation is reported as (where = "line N", rule = "XSD: <libxml2's message>").
 */
#ifndef MST_XSD_H
#define MST_XSD_H

#include <stddef.h>

#include "mst_check.h"

/* Validates the file at xml_path. Returns the number of violations (0: valid). A document that is not
 * well-formed XML is not validated: 0, and *well_formed (if not NULL) is set to 0 (the description parser
 * names the first error); a path that is not a regular file counts as one violation. */
size_t mst_xsd_validate_fmi2(const char *xml_path, int *well_formed, mst_check_report report, void *user);

#endif
