/* mst_ssp_read.c: an SSP 1.0 archive written by mst_ssp_export read back as a case folder (mst_ssp.h).
 *
 * The FMUs, the connections and the parameter values are taken from SystemStructure.ssd and the .ssv files
 * it binds; everything SSP cannot carry from resources/aerocosim/case.json. The rebuilt case.json is the
 * archived one with its "fmus", "connections" and "parameters" replaced, so a user who edits the system in
 * another SSP tool (a connection, a parameter value) gets that edit in our master.
 */
#include "mst_ssp.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cjson/cJSON.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include "mst_unzip.h"

#define SSD_NS "http://ssp-standard.org/SSP1/SystemStructureDescription"
#define SSV_NS "http://ssp-standard.org/SSP1/SystemStructureParameterValues"

static void ssp_rerr(char *err, size_t n, const char *fmt, ...)
{
    if (!err || !n) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
}

int mst_ssp_is_archive(const char *path)
{
    size_t n = path ? strlen(path) : 0;
    struct stat st;
    return n > 4 && strcmp(path + n - 4, ".ssp") == 0 && stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static int ssp_is(const xmlNode *n, const char *ns, const char *name)
{
    return n->type == XML_ELEMENT_NODE && n->ns && strcmp((const char *)n->ns->href, ns) == 0 &&
           strcmp((const char *)n->name, name) == 0;
}

/* The first child node of n (any kind), or NULL. */
static const xmlNode *ssp_first(const xmlNode *n)
{
    return n ? n->children : NULL;
}

static const xmlNode *ssp_child(const xmlNode *n, const char *ns, const char *name)
{
    for (const xmlNode *k = n ? n->children : NULL; k; k = k->next)
        if (ssp_is(k, ns, name)) return k;
    return NULL;
}

/* An attribute's value copied into buf; -1 (with err) if it is missing and required. */
static int ssp_attr(const xmlNode *n, const char *name, char *buf, size_t len, int required, const char *file,
                    char *err, size_t err_len)
{
    xmlChar *v = xmlGetProp(n, BAD_CAST name);
    if (!v) {
        buf[0] = '\0';
        if (required)
            ssp_rerr(err, err_len, "%s line %d: <%s> has no attribute %s", file, n->line, (const char *)n->name, name);
        return required ? -1 : 0;
    }
    int fits = snprintf(buf, len, "%s", (const char *)v) < (int)len;
    xmlFree(v);
    if (!fits) ssp_rerr(err, err_len, "%s line %d: <%s> attribute %s is too long", file, n->line, (const char *)n->name, name);
    return fits ? 0 : -1;
}

/* A plain file name: no folder part, not empty, not "." or "..". */
static int ssp_plain_name(const char *s)
{
    return s[0] && !strchr(s, '/') && !strchr(s, '\\') && strcmp(s, ".") != 0 && strcmp(s, "..") != 0;
}

static xmlDocPtr ssp_read_xml(const char *path, const char *shown, char *err, size_t err_len)
{
    /* no network, no entity substitution, no DTD loading: a description never needs one */
    xmlDocPtr doc = xmlReadFile(path, NULL, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    if (!doc) {
        const xmlError *e = xmlGetLastError();
        ssp_rerr(err, err_len, "%s: not well-formed XML%s%s", shown, e && e->message ? ": " : "",
                 e && e->message ? e->message : "");
        return NULL;
    }
    if (doc->intSubset) {
        ssp_rerr(err, err_len, "%s: a document type declaration is not allowed", shown);
        xmlFreeDoc(doc);
        return NULL;
    }
    return doc;
}

/* The jig twist found in aero's .ssv (applied from jig.json by the master: the two must agree). */
typedef struct ssp_jig {
    int n;
    double v[3]; /* rad */
} ssp_jig;

/* Parameters of one .ssv into params[role] (objects name -> {value, source}). */
static int ssp_read_ssv(const char *root, const char *src, const char *role, cJSON *params, ssp_jig *jig,
                        char *err, size_t err_len)
{
    char path[4096], shown[1200];
    snprintf(path, sizeof path, "%s/%s", root, src);
    snprintf(shown, sizeof shown, "%s", src);
    if (strncmp(src, "resources/", 10) != 0 || !ssp_plain_name(src + 10)) {
        ssp_rerr(err, err_len, "SystemStructure.ssd: component %s: parameter binding source \"%s\" must be a file in "
                 "resources/", role, src);
        return -1;
    }
    xmlDocPtr doc = ssp_read_xml(path, shown, err, err_len);
    if (!doc) return -1;
    int rc = -1;
    const xmlNode *ps = xmlDocGetRootElement(doc);
    if (!ps || !ssp_is(ps, SSV_NS, "ParameterSet")) {
        ssp_rerr(err, err_len, "%s: the root element is not ssv:ParameterSet", shown);
        goto done;
    }
    cJSON *obj = cJSON_GetObjectItemCaseSensitive(params, role);
    if (!obj) obj = cJSON_AddObjectToObject(params, role);
    for (const xmlNode *p = ssp_first(ssp_child(ps, SSV_NS, "Parameters")); p; p = p->next) {
        if (!ssp_is(p, SSV_NS, "Parameter")) continue;
        char name[256], desc[512], val[64];
        if (ssp_attr(p, "name", name, sizeof name, 1, shown, err, err_len)) goto done;
        if (ssp_attr(p, "description", desc, sizeof desc, 0, shown, err, err_len)) goto done;
        const xmlNode *real = ssp_child(p, SSV_NS, "Real");
        if (!real) {
            ssp_rerr(err, err_len, "%s line %d: parameter %s: only ssv:Real values are used by this system", shown,
                     p->line, name);
            goto done;
        }
        if (ssp_attr(real, "value", val, sizeof val, 1, shown, err, err_len)) goto done;
        char *end;
        errno = 0;
        double v = strtod(val, &end);
        if (end == val || *end || errno || !isfinite(v)) {
            ssp_rerr(err, err_len, "%s line %d: parameter %s: value \"%s\" is not a finite number", shown, real->line,
                     name, val);
            goto done;
        }
        if (strcmp(role, MST_ROLE_AERO) == 0 && strncmp(name, "jig_twist[", 10) == 0) {
            int k = name[10] - '0';
            if (k < 0 || k > 2 || strcmp(name + 11, "]") != 0) {
                ssp_rerr(err, err_len, "%s: parameter %s: unknown jig section", shown, name);
                goto done;
            }
            jig->v[k] = v;
            jig->n |= 1 << k;
            continue;
        }
        if (cJSON_GetObjectItemCaseSensitive(obj, name)) {
            ssp_rerr(err, err_len, "%s: parameter %s.%s is given twice", shown, role, name);
            goto done;
        }
        cJSON *e = cJSON_AddObjectToObject(obj, name);
        cJSON_AddNumberToObject(e, "value", v);
        cJSON_AddStringToObject(e, "source", desc[0] ? desc : src);
    }
    rc = 0;
done:
    xmlFreeDoc(doc);
    return rc;
}

/* The system of the .ssd into fmus, connections and params; the system's name into name. */
static int ssp_read_ssd(const char *root, cJSON *fmus, cJSON *conns, cJSON *params, ssp_jig *jig, char *name,
                        size_t name_len, char *err, size_t err_len)
{
    const char *shown = "SystemStructure.ssd";
    char path[4096];
    snprintf(path, sizeof path, "%s/SystemStructure.ssd", root);
    xmlDocPtr doc = ssp_read_xml(path, shown, err, err_len);
    if (!doc) return -1;
    int rc = -1;
    const xmlNode *top = xmlDocGetRootElement(doc);
    if (!top || !ssp_is(top, SSD_NS, "SystemStructureDescription")) {
        ssp_rerr(err, err_len, "%s: the root element is not ssd:SystemStructureDescription (SSP 1.0)", shown);
        goto done;
    }
    const xmlNode *sys = ssp_child(top, SSD_NS, "System");
    if (!sys) {
        ssp_rerr(err, err_len, "%s: no ssd:System", shown);
        goto done;
    }
    if (ssp_attr(sys, "name", name, name_len, 1, shown, err, err_len)) goto done;
    if (!ssp_plain_name(name)) snprintf(name, name_len, "case");
    for (const xmlNode *k = ssp_first(ssp_child(sys, SSD_NS, "Elements")); k; k = k->next) {
        if (k->type != XML_ELEMENT_NODE) continue;
        if (!ssp_is(k, SSD_NS, "Component")) {
            ssp_rerr(err, err_len, "%s line %d: <%s>: only FMU components are supported in a case", shown, k->line,
                     (const char *)k->name);
            goto done;
        }
        char role[64], src[600], type[128];
        if (ssp_attr(k, "name", role, sizeof role, 1, shown, err, err_len) ||
            ssp_attr(k, "source", src, sizeof src, 1, shown, err, err_len) ||
            ssp_attr(k, "type", type, sizeof type, 0, shown, err, err_len))
            goto done;
        if (type[0] && strcmp(type, "application/x-fmu-sharedlibrary") != 0) {
            ssp_rerr(err, err_len, "%s line %d: component %s: type \"%s\" is not an FMU", shown, k->line, role, type);
            goto done;
        }
        if (strncmp(src, "resources/", 10) != 0 || !ssp_plain_name(src + 10)) {
            ssp_rerr(err, err_len, "%s line %d: component %s: source \"%s\" must be an FMU in resources/", shown,
                     k->line, role, src);
            goto done;
        }
        if (cJSON_GetObjectItemCaseSensitive(fmus, role)) {
            ssp_rerr(err, err_len, "%s line %d: component %s is given twice", shown, k->line, role);
            goto done;
        }
        cJSON_AddStringToObject(fmus, role, src + 10);
        for (const xmlNode *b = ssp_first(ssp_child(k, SSD_NS, "ParameterBindings")); b; b = b->next) {
            if (!ssp_is(b, SSD_NS, "ParameterBinding")) continue;
            char bsrc[600];
            if (ssp_attr(b, "source", bsrc, sizeof bsrc, 1, shown, err, err_len)) goto done;
            if (ssp_read_ssv(root, bsrc, role, params, jig, err, err_len)) goto done;
        }
    }
    for (const xmlNode *k = ssp_first(ssp_child(sys, SSD_NS, "Connections")); k; k = k->next) {
        if (!ssp_is(k, SSD_NS, "Connection")) continue;
        char se[64], sc[256], ee[64], ec[256], text[700];
        if (ssp_attr(k, "startElement", se, sizeof se, 1, shown, err, err_len) ||
            ssp_attr(k, "startConnector", sc, sizeof sc, 1, shown, err, err_len) ||
            ssp_attr(k, "endElement", ee, sizeof ee, 1, shown, err, err_len) ||
            ssp_attr(k, "endConnector", ec, sizeof ec, 1, shown, err, err_len))
            goto done;
        snprintf(text, sizeof text, "%s.%s -> %s.%s", se, sc, ee, ec);
        cJSON_AddItemToArray(conns, cJSON_CreateString(text));
    }
    rc = 0;
done:
    xmlFreeDoc(doc);
    return rc;
}

static char *ssp_read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    struct stat st;
    char *buf = NULL;
    if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode) && st.st_size < (1 << 26)) {
        buf = malloc((size_t)st.st_size + 1);
        if (buf && fread(buf, 1, (size_t)st.st_size, f) == (size_t)st.st_size)
            buf[st.st_size] = '\0';
        else {
            free(buf);
            buf = NULL;
        }
    }
    fclose(f);
    return buf;
}

/* Moves resources/aerocosim/ *.json (but case.json) into the rebuilt case folder. */
static int ssp_move_case_files(const char *root, const char *dir, char *err, size_t err_len)
{
    char src_dir[4096];
    snprintf(src_dir, sizeof src_dir, "%s/resources/aerocosim", root);
    DIR *d = opendir(src_dir);
    if (!d) return ssp_rerr(err, err_len, "the archive has no resources/aerocosim/ (the master's case files)"), -1;
    struct dirent *e;
    int rc = 0;
    while (!rc && (e = readdir(d)) != NULL) {
        size_t n = strlen(e->d_name);
        if (n < 6 || strcmp(e->d_name + n - 5, ".json") != 0 || strcmp(e->d_name, "case.json") == 0) continue;
        char from[4600], to[4600];
        snprintf(from, sizeof from, "%s/%s", src_dir, e->d_name);
        snprintf(to, sizeof to, "%s/%s", dir, e->d_name);
        if (rename(from, to) != 0) {
            ssp_rerr(err, err_len, "cannot move %s to %s: %s", from, to, strerror(errno));
            rc = -1;
        }
    }
    closedir(d);
    return rc;
}

char *mst_ssp_unpack(const char *ssp_path, char **case_dir, char **fmu_dir, char *err, size_t err_len)
{
    char e2[10000] = "";
    *case_dir = *fmu_dir = NULL;
    char *root = mst_unzip_to_tmp(ssp_path, e2, sizeof e2);
    if (!root) {
        ssp_rerr(err, err_len, "%s: %s", ssp_path, e2);
        return NULL;
    }
    cJSON *fmus = cJSON_CreateObject(), *conns = cJSON_CreateArray(), *params = cJSON_CreateObject();
    cJSON *cj = NULL;
    char name[256], dir[4400], path[4600];
    ssp_jig jig = {0, {0, 0, 0}};
    char *text = NULL;
    int ok = 0;
    if (!fmus || !conns || !params) {
        snprintf(e2, sizeof e2, "out of memory");
        goto done;
    }
    if (ssp_read_ssd(root, fmus, conns, params, &jig, name, sizeof name, e2, sizeof e2)) goto done;
    snprintf(path, sizeof path, "%s/resources/aerocosim/case.json", root);
    text = ssp_read_text(path);
    if (!text) {
        snprintf(e2, sizeof e2, "resources/aerocosim/case.json: missing or unreadable (the master's case data)");
        goto done;
    }
    cj = cJSON_Parse(text);
    if (!cj || !cJSON_IsObject(cj)) {
        snprintf(e2, sizeof e2, "resources/aerocosim/case.json: not a JSON object");
        goto done;
    }
    cJSON_ReplaceItemInObjectCaseSensitive(cj, "fmus", fmus);
    fmus = NULL;
    cJSON_ReplaceItemInObjectCaseSensitive(cj, "connections", conns);
    conns = NULL;
    if (cJSON_GetObjectItemCaseSensitive(cj, "parameters"))
        cJSON_ReplaceItemInObjectCaseSensitive(cj, "parameters", params);
    else
        cJSON_AddItemToObject(cj, "parameters", params);
    params = NULL;
    snprintf(dir, sizeof dir, "%s/%s", root, name);
    if (mkdir(dir, 0700) != 0) {
        snprintf(e2, sizeof e2, "cannot create %s: %s", dir, strerror(errno));
        goto done;
    }
    if (ssp_move_case_files(root, dir, e2, sizeof e2)) goto done;
    char *out = cJSON_Print(cj);
    snprintf(path, sizeof path, "%s/case.json", dir);
    FILE *f = out ? fopen(path, "w") : NULL;
    int wrote = f && fputs(out, f) >= 0;
    if (f && fclose(f) != 0) wrote = 0;
    free(out);
    if (!wrote) {
        snprintf(e2, sizeof e2, "cannot write the rebuilt %s", path);
        goto done;
    }
    if (jig.n) { /* the master applies jig.json: an .ssv that says otherwise is refused, not ignored */
        mst_case *c = mst_case_load(dir, e2, sizeof e2);
        if (!c) goto done;
        double j[3];
        int has = mst_case_jig(c, j);
        mst_case_free(&c);
        for (int k = 0; k < 3; ++k)
            if (!has || !(jig.n & (1 << k)) || j[k] != jig.v[k]) {
                snprintf(e2, sizeof e2, "resources/aero.ssv: jig_twist[%d] = %.17g rad differs from the archived "
                         "jig.json (%.17g rad): edit the jig with `aerocosim jig` on the case folder", k, jig.v[k],
                         has ? j[k] : NAN);
                goto done;
            }
    }
    *case_dir = strdup(dir);
    snprintf(path, sizeof path, "%s/resources", root);
    *fmu_dir = strdup(path);
    ok = *case_dir && *fmu_dir;
    if (!ok) snprintf(e2, sizeof e2, "out of memory");
done:
    free(text);
    cJSON_Delete(cj);
    cJSON_Delete(fmus);
    cJSON_Delete(conns);
    cJSON_Delete(params);
    if (!ok) {
        ssp_rerr(err, err_len, "%s: %s", ssp_path, e2);
        free(*case_dir);
        free(*fmu_dir);
        *case_dir = *fmu_dir = NULL;
        mst_rmtree(root);
        free(root);
        return NULL;
    }
    return root;
}
