/* mst_ssp_write.c: exports a case's coupled system as an SSP 1.0 archive (layout in mst_ssp.h). */
#include "mst_ssp.h"

#include <dirent.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <libxml/xmlwriter.h>
#include <minizip/zip.h>
#include <zlib.h>

#include "mst_md.h"

#define SSD_NS "http://ssp-standard.org/SSP1/SystemStructureDescription"
#define SSC_NS "http://ssp-standard.org/SSP1/SystemStructureCommon"
#define SSV_NS "http://ssp-standard.org/SSP1/SystemStructureParameterValues"

static const char *const ssp_roles[] = {MST_ROLE_AERO, MST_ROLE_STRUCTURE, MST_ROLE_TRIM, MST_ROLE_MISSION};
#define SSP_N_ROLES 4

static void ssp_err(char *err, size_t n, const char *fmt, ...)
{
    if (!err || !n) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
}

/* One connector of a component: a variable name and its SSP kind. */
typedef struct ssp_conn {
    const char *name; /* owned by the unit's model description */
    const char *kind; /* "input", "output", "parameter" */
} ssp_conn;

typedef struct ssp_conns {
    ssp_conn *v;
    size_t n, cap;
} ssp_conns;

static int ssp_conns_add(ssp_conns *c, const char *name, const char *kind)
{
    for (size_t i = 0; i < c->n; ++i)
        if (strcmp(c->v[i].name, name) == 0) return 0;
    if (c->n == c->cap) {
        size_t cap = c->cap ? 2 * c->cap : 64;
        ssp_conn *v = realloc(c->v, cap * sizeof *v);
        if (!v) return -1;
        c->v = v;
        c->cap = cap;
    }
    c->v[c->n].name = name;
    c->v[c->n].kind = kind;
    ++c->n;
    return 0;
}

/* The name of the input or output variable with value reference vr. */
static const char *ssp_var_name(const mst_md *md, unsigned vr, mst_causality causality)
{
    for (size_t i = 0; i < md->n_vars; ++i)
        if (md->vars[i].vr == vr && md->vars[i].causality == causality && md->vars[i].type == MST_REAL)
            return md->vars[i].name;
    return NULL;
}

static int ssp_role_index(const char *role)
{
    for (int r = 0; r < SSP_N_ROLES; ++r)
        if (strcmp(role, ssp_roles[r]) == 0) return r;
    return -1;
}

/* ---- XML documents into memory buffers ---- */

static xmlTextWriterPtr ssp_writer(xmlBufferPtr *buf)
{
    *buf = xmlBufferCreate();
    if (!*buf) return NULL;
    xmlTextWriterPtr w = xmlNewTextWriterMemory(*buf, 0);
    if (!w) {
        xmlBufferFree(*buf);
        return NULL;
    }
    xmlTextWriterSetIndent(w, 1);
    xmlTextWriterSetIndentString(w, BAD_CAST "  ");
    xmlTextWriterStartDocument(w, "1.0", "UTF-8", NULL);
    return w;
}

#define W_START(w, name) xmlTextWriterStartElement(w, BAD_CAST(name))
#define W_END(w) xmlTextWriterEndElement(w)
#define W_ATTR(w, name, value) xmlTextWriterWriteAttribute(w, BAD_CAST(name), BAD_CAST(value))

static void ssp_attr_double(xmlTextWriterPtr w, const char *name, double v)
{
    char s[40];
    snprintf(s, sizeof s, "%.17g", v); /* round-trips every double exactly */
    W_ATTR(w, name, s);
}

/* resources/<role>.ssv: the case's parameters of the role (and aero's jig twist). */
static xmlBufferPtr ssp_write_ssv(const mst_case *c, const char *role, size_t *n_params)
{
    xmlBufferPtr buf;
    xmlTextWriterPtr w = ssp_writer(&buf);
    if (!w) return NULL;
    W_START(w, "ssv:ParameterSet");
    xmlTextWriterWriteAttribute(w, BAD_CAST "xmlns:ssv", BAD_CAST SSV_NS);
    W_ATTR(w, "version", "1.0");
    W_ATTR(w, "name", role);
    W_START(w, "ssv:Parameters");
    *n_params = 0;
    for (size_t i = 0; i < mst_case_n_params(c); ++i) {
        const mst_case_param *p = mst_case_param_at(c, i);
        if (strcmp(p->role, role) != 0) continue;
        W_START(w, "ssv:Parameter");
        W_ATTR(w, "name", p->name);
        if (p->source[0]) W_ATTR(w, "description", p->source);
        W_START(w, "ssv:Real");
        ssp_attr_double(w, "value", p->value);
        W_END(w);
        W_END(w);
        ++*n_params;
    }
    double jig[3];
    if (strcmp(role, MST_ROLE_AERO) == 0 && mst_case_jig(c, jig))
        for (int k = 0; k < 3; ++k) {
            char name[32];
            snprintf(name, sizeof name, "jig_twist[%d]", k);
            W_START(w, "ssv:Parameter");
            W_ATTR(w, "name", name);
            W_ATTR(w, "description", "jig twist (rad) from the case's jig.json (aerocosim jig)");
            W_START(w, "ssv:Real");
            ssp_attr_double(w, "value", jig[k]);
            W_END(w);
            W_END(w);
            ++*n_params;
        }
    W_END(w);
    W_END(w);
    xmlTextWriterEndDocument(w);
    xmlFreeTextWriter(w);
    return buf;
}

/* SystemStructure.ssd. conns[r] are the connectors of role r (NULL FMU name: no such role). */
static xmlBufferPtr ssp_write_ssd(const mst_case *c, mst_system *s, const char *name, ssp_conns conns[SSP_N_ROLES],
                                  const int has_ssv[SSP_N_ROLES], char *err, size_t err_len)
{
    xmlBufferPtr buf;
    xmlTextWriterPtr w = ssp_writer(&buf);
    if (!w) return ssp_err(err, err_len, "out of memory"), NULL;
    W_START(w, "ssd:SystemStructureDescription");
    xmlTextWriterWriteAttribute(w, BAD_CAST "xmlns:ssd", BAD_CAST SSD_NS);
    xmlTextWriterWriteAttribute(w, BAD_CAST "xmlns:ssc", BAD_CAST SSC_NS);
    W_ATTR(w, "version", "1.0");
    W_ATTR(w, "name", name);
    W_ATTR(w, "generationTool", "aerocosim export-ssp");
    W_START(w, "ssd:System");
    W_ATTR(w, "name", name);
    W_ATTR(w, "description", "the coupled aerostructural and mission system of an aerocosim case");
    W_START(w, "ssd:Elements");
    for (int r = 0; r < SSP_N_ROLES; ++r) {
        const char *fmu = mst_case_fmu_file(c, ssp_roles[r]);
        if (!fmu) continue;
        const mst_md *md = mst_fmu_md(mst_system_unit(s, ssp_roles[r]));
        char src[600];
        snprintf(src, sizeof src, "resources/%s", fmu);
        W_START(w, "ssd:Component");
        W_ATTR(w, "name", ssp_roles[r]);
        W_ATTR(w, "type", "application/x-fmu-sharedlibrary");
        W_ATTR(w, "source", src);
        if (md->description) W_ATTR(w, "description", md->description);
        if (conns[r].n) {
            W_START(w, "ssd:Connectors");
            for (size_t i = 0; i < conns[r].n; ++i) {
                W_START(w, "ssd:Connector");
                W_ATTR(w, "name", conns[r].v[i].name);
                W_ATTR(w, "kind", conns[r].v[i].kind);
                W_START(w, "ssc:Real");
                W_END(w);
                W_END(w);
            }
            W_END(w);
        }
        if (has_ssv[r]) {
            char ssv[64];
            snprintf(ssv, sizeof ssv, "resources/%s.ssv", ssp_roles[r]);
            W_START(w, "ssd:ParameterBindings");
            W_START(w, "ssd:ParameterBinding");
            W_ATTR(w, "type", "application/x-ssp-parameter-set");
            W_ATTR(w, "source", ssv);
            W_END(w);
            W_END(w);
        }
        W_END(w);
    }
    W_END(w); /* Elements */
    W_START(w, "ssd:Connections");
    for (size_t i = 0; i < mst_system_n_links(s); ++i) {
        const char *rf, *rt;
        unsigned vf, vt;
        mst_system_link_at(s, i, &rf, &vf, &rt, &vt);
        const char *nf = ssp_var_name(mst_fmu_md(mst_system_unit(s, rf)), vf, MST_OUTPUT);
        const char *nt = ssp_var_name(mst_fmu_md(mst_system_unit(s, rt)), vt, MST_INPUT);
        W_START(w, "ssd:Connection");
        W_ATTR(w, "startElement", rf);
        W_ATTR(w, "startConnector", nf);
        W_ATTR(w, "endElement", rt);
        W_ATTR(w, "endConnector", nt);
        W_END(w);
    }
    W_END(w); /* Connections */
    W_END(w); /* System */
    W_START(w, "ssd:Annotations");
    W_START(w, "ssc:Annotation");
    W_ATTR(w, "type", "org.aerocosim.master");
    W_START(w, "aerocosim");
    W_ATTR(w, "case", "resources/aerocosim/case.json");
    xmlTextWriterWriteString(w, BAD_CAST "The master algorithm (fixed-point FSI inside a Newton trim, load cases, jig "
                                         "twist, coupled mission) and its settings are not expressible in SSP 1.0: "
                                         "they are the JSON files of resources/aerocosim/ (cases/README.md).");
    W_END(w);
    W_END(w);
    W_END(w);
    W_END(w); /* SystemStructureDescription */
    xmlTextWriterEndDocument(w);
    xmlFreeTextWriter(w);
    return buf;
}

/* ---- the zip archive ---- */

static int ssp_zip_add(zipFile z, const char *name, const void *data, size_t n)
{
    zip_fileinfo zi;
    memset(&zi, 0, sizeof zi);
    if (zipOpenNewFileInZip64(z, name, &zi, NULL, 0, NULL, 0, NULL, Z_DEFLATED, Z_DEFAULT_COMPRESSION, n > 0xfffffffful) !=
        ZIP_OK)
        return -1;
    int rc = zipWriteInFileInZip(z, data, (unsigned)n) == ZIP_OK ? 0 : -1;
    if (zipCloseFileInZip(z) != ZIP_OK) rc = -1;
    return rc;
}

static int ssp_zip_add_file(zipFile z, const char *name, const char *path, char *err, size_t err_len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return ssp_err(err, err_len, "export-ssp: cannot read %s: %s", path, strerror(errno)), -1;
    struct stat st;
    if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) {
        fclose(f);
        return ssp_err(err, err_len, "export-ssp: %s is not a regular file", path), -1;
    }
    unsigned char *data = malloc(st.st_size > 0 ? (size_t)st.st_size : 1);
    size_t n = data ? fread(data, 1, (size_t)st.st_size, f) : 0;
    fclose(f);
    if (!data || n != (size_t)st.st_size) {
        free(data);
        return ssp_err(err, err_len, "export-ssp: cannot read %s", path), -1;
    }
    int rc = ssp_zip_add(z, name, data, n);
    free(data);
    if (rc) ssp_err(err, err_len, "export-ssp: cannot add %s to the archive", name);
    return rc;
}

/* The case's JSON files (every regular *.json of its folder) into resources/aerocosim/. */
static int ssp_zip_case_files(zipFile z, const char *case_dir, char *err, size_t err_len)
{
    DIR *d = opendir(case_dir);
    if (!d) return ssp_err(err, err_len, "export-ssp: cannot list %s: %s", case_dir, strerror(errno)), -1;
    struct dirent *e;
    int rc = 0;
    while (!rc && (e = readdir(d)) != NULL) {
        size_t n = strlen(e->d_name);
        if (n < 6 || strcmp(e->d_name + n - 5, ".json") != 0) continue;
        char path[4096], name[600];
        snprintf(path, sizeof path, "%s/%s", case_dir, e->d_name);
        struct stat st;
        if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) continue;
        snprintf(name, sizeof name, "resources/aerocosim/%s", e->d_name);
        rc = ssp_zip_add_file(z, name, path, err, err_len);
    }
    closedir(d);
    return rc;
}

static const char *ssp_case_name(const char *case_dir, char *buf, size_t n)
{
    snprintf(buf, n, "%s", case_dir);
    size_t len = strlen(buf);
    while (len > 1 && buf[len - 1] == '/') buf[--len] = '\0';
    const char *slash = strrchr(buf, '/');
    return slash ? slash + 1 : buf;
}

int mst_ssp_export(const mst_case *c, mst_system *s, const char *fmu_dir, const char *out_path, char *err,
                   size_t err_len)
{
    ssp_conns conns[SSP_N_ROLES];
    memset(conns, 0, sizeof conns);
    xmlBufferPtr ssv[SSP_N_ROLES] = {NULL, NULL, NULL, NULL}, ssd = NULL;
    int has_ssv[SSP_N_ROLES] = {0, 0, 0, 0};
    int rc = -1;
    zipFile z = NULL;
    char tmp[4096] = "";

    /* connectors: every connected variable, then every bound parameter */
    for (size_t i = 0; i < mst_system_n_links(s); ++i) {
        const char *rf, *rt;
        unsigned vf, vt;
        mst_system_link_at(s, i, &rf, &vf, &rt, &vt);
        const char *nf = ssp_var_name(mst_fmu_md(mst_system_unit(s, rf)), vf, MST_OUTPUT);
        const char *nt = ssp_var_name(mst_fmu_md(mst_system_unit(s, rt)), vt, MST_INPUT);
        if (!nf || !nt) {
            ssp_err(err, err_len, "export-ssp: connection %s -> %s: no variable with its value reference", rf, rt);
            goto done;
        }
        if (ssp_conns_add(&conns[ssp_role_index(rf)], nf, "output") ||
            ssp_conns_add(&conns[ssp_role_index(rt)], nt, "input"))
            goto oom;
    }
    for (int r = 0; r < SSP_N_ROLES; ++r) {
        if (!mst_case_fmu_file(c, ssp_roles[r])) continue;
        const mst_md *md = mst_fmu_md(mst_system_unit(s, ssp_roles[r]));
        size_t n = 0;
        ssv[r] = ssp_write_ssv(c, ssp_roles[r], &n);
        if (!ssv[r]) goto oom;
        has_ssv[r] = n > 0;
        for (size_t i = 0; i < md->n_vars; ++i) {
            const mst_var *v = &md->vars[i];
            if (v->causality != MST_PARAMETER) continue;
            int bound = strcmp(ssp_roles[r], MST_ROLE_AERO) == 0 && strncmp(v->name, "jig_twist[", 10) == 0 &&
                        has_ssv[r];
            for (size_t k = 0; !bound && k < mst_case_n_params(c); ++k) {
                const mst_case_param *p = mst_case_param_at(c, k);
                bound = strcmp(p->role, ssp_roles[r]) == 0 && strcmp(p->name, v->name) == 0;
            }
            if (bound && ssp_conns_add(&conns[r], v->name, "parameter")) goto oom;
        }
    }
    char nbuf[1024];
    const char *name = ssp_case_name(mst_case_dir(c), nbuf, sizeof nbuf);
    ssd = ssp_write_ssd(c, s, name, conns, has_ssv, err, err_len);
    if (!ssd) goto done;

    /* complete or nothing: a temporary sibling renamed at the end */
    snprintf(tmp, sizeof tmp, "%s.tmp-%ld", out_path, (long)getpid());
    z = zipOpen64(tmp, APPEND_STATUS_CREATE);
    if (!z) {
        ssp_err(err, err_len, "export-ssp: cannot create %s: %s", tmp, strerror(errno));
        tmp[0] = '\0';
        goto done;
    }
    if (ssp_zip_add(z, "SystemStructure.ssd", xmlBufferContent(ssd), (size_t)xmlBufferLength(ssd))) goto zfail;
    for (int r = 0; r < SSP_N_ROLES; ++r) {
        const char *fmu = mst_case_fmu_file(c, ssp_roles[r]);
        if (!fmu) continue;
        char zname[600], path[4096];
        snprintf(zname, sizeof zname, "resources/%s", fmu);
        snprintf(path, sizeof path, "%s/%s", fmu_dir, fmu);
        if (ssp_zip_add_file(z, zname, path, err, err_len)) goto done;
        if (has_ssv[r]) {
            snprintf(zname, sizeof zname, "resources/%s.ssv", ssp_roles[r]);
            if (ssp_zip_add(z, zname, xmlBufferContent(ssv[r]), (size_t)xmlBufferLength(ssv[r]))) goto zfail;
        }
    }
    if (ssp_zip_case_files(z, mst_case_dir(c), err, err_len)) goto done;
    int zc = zipClose(z, NULL);
    z = NULL;
    if (zc != ZIP_OK) goto zfail;
    if (rename(tmp, out_path) != 0) {
        ssp_err(err, err_len, "export-ssp: cannot rename %s to %s: %s", tmp, out_path, strerror(errno));
        goto done;
    }
    tmp[0] = '\0';
    rc = 0;
    goto done;
zfail:
    ssp_err(err, err_len, "export-ssp: cannot write the archive %s", tmp);
    goto done;
oom:
    ssp_err(err, err_len, "export-ssp: out of memory");
done:
    if (z) zipClose(z, NULL);
    if (tmp[0]) unlink(tmp);
    for (int r = 0; r < SSP_N_ROLES; ++r) {
        free(conns[r].v);
        if (ssv[r]) xmlBufferFree(ssv[r]);
    }
    if (ssd) xmlBufferFree(ssd);
    return rc;
}
