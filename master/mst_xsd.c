/* mst_xsd.c: FMI 2.0 XSD validation with libxml2 (xmlschemas), the schema read from the embedded table. */
#include "mst_xsd.h"

#include <libxml/parser.h>
#include <libxml/parserInternals.h>
#include <libxml/xmlschemas.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "mst_embedded.h"

typedef struct xsd_sink {
    mst_check_report report;
    void *user;
    size_t n;
} xsd_sink;

static const mst_embedded_file *xsd_find(const char *url)
{
    if (!url) return NULL;
    const char *base = strrchr(url, '/');
    base = base ? base + 1 : url;
    for (size_t i = 0; i < mst_fmi2_xsd_count; ++i)
        if (!strcmp(mst_fmi2_xsd[i].name, base)) return &mst_fmi2_xsd[i];
    return NULL;
}

/* The schema's includes come from the table; nothing else is loaded while the schema is parsed. */
static xmlParserInputPtr xsd_loader(const char *url, const char *id, xmlParserCtxtPtr ctxt)
{
    (void)id;
    const mst_embedded_file *e = xsd_find(url);
    if (!e) return NULL;
    xmlParserInputBufferPtr buf =
        xmlParserInputBufferCreateMem((const char *)e->data, (int)e->size, XML_CHAR_ENCODING_NONE);
    if (!buf) return NULL;
    xmlParserInputPtr in = xmlNewIOInputStream(ctxt, buf, XML_CHAR_ENCODING_NONE);
    if (!in) {
        xmlFreeParserInputBuffer(buf);
        return NULL;
    }
    in->filename = (const char *)xmlStrdup((const xmlChar *)e->name);
    return in;
}

static void xsd_error(void *user, xmlErrorPtr e)
{
    xsd_sink *s = user;
    char where[32], rule[1200];
    snprintf(where, sizeof where, "line %d", e->line);
    snprintf(rule, sizeof rule, "XSD: %s", e->message ? e->message : "(no message)");
    size_t l = strlen(rule);
    while (l > 0 && (rule[l - 1] == '\n' || rule[l - 1] == ' ')) rule[--l] = '\0';
    s->report(s->user, where, rule);
    s->n++;
}

/* libxml2's generic error output stays silent (as mst_md.c sets it): messages go through the structured handler */
static void xsd_quiet(void *user, const char *fmt, ...)
{
    (void)user, (void)fmt;
}

size_t mst_xsd_validate_fmi2(const char *xml_path, int *well_formed, mst_check_report report, void *user)
{
    xsd_sink sink = {report, user, 0};
    if (well_formed) *well_formed = 1;
    struct stat st;
    if (!xml_path || stat(xml_path, &st) != 0 || !S_ISREG(st.st_mode)) { /* a FIFO would block the reader */
        report(user, "file", "not a readable regular file");
        return 1;
    }
    const mst_embedded_file *main = xsd_find("fmi2ModelDescription.xsd");
    xmlExternalEntityLoader old = xmlGetExternalEntityLoader();
    xmlSetExternalEntityLoader(xsd_loader);
    xmlSetGenericErrorFunc(NULL, xsd_quiet);
    xmlSchemaParserCtxtPtr pc = main ? xmlSchemaNewMemParserCtxt((const char *)main->data, (int)main->size) : NULL;
    xmlSchemaPtr schema = pc ? xmlSchemaParse(pc) : NULL;
    xmlSetExternalEntityLoader(old);
    if (!schema) {
        report(user, "schema", "the built-in FMI 2.0 XSD does not parse (a build problem)");
        sink.n = 1;
    } else {
        xmlParserCtxtPtr dc = xmlNewParserCtxt();
        xmlDocPtr doc = NULL;
        if (dc) doc = xmlCtxtReadFile(dc, xml_path, NULL, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
        if (!doc) {
            if (well_formed) *well_formed = 0;
        } else {
            xmlSchemaValidCtxtPtr vc = xmlSchemaNewValidCtxt(schema);
            if (vc) {
                xmlSchemaSetValidStructuredErrors(vc, xsd_error, &sink);
                if (xmlSchemaValidateDoc(vc, doc) < 0 && sink.n == 0) {
                    report(user, "file", "XSD validation could not run (libxml2 internal error)");
                    sink.n = 1;
                }
                xmlSchemaFreeValidCtxt(vc);
            }
            xmlFreeDoc(doc);
        }
        if (dc) xmlFreeParserCtxt(dc);
    }
    xmlSchemaFree(schema);
    if (pc) xmlSchemaFreeParserCtxt(pc);
    return sink.n;
}
