/* mkmesh · test meshes of a requested size, as binary glTF
 *
 * What it does: writes a mesh of about N triangles to a .glb file (one mesh,
 *               POSITION and indices, NORMAL with --normals), the same file
 *               for the same arguments on every machine:
 *                 ball      a sphere of six g x g grids (a "cube sphere":
 *                           triangles of nearly one size, no poles), pushed
 *                           in and out along the radius by a sum of waves
 *                 terrain   a g x g height field of waves over [-2, 2]^2
 *                 ball-on-terrain (default) half the triangles each: the ball
 *                           resting on the terrain, so that rays leaving one
 *                           surface meet the other
 *               The file has a camera that fills the picture with the mesh,
 *               from above and in front (the view common/scene_gltf.h picks
 *               for a file without one shows it small: a benchmark of
 *               primary rays would time mostly misses).
 * Run:          build/bin/mkmesh 100000 build/bench/mesh_100k.glb
 *               build/bin/07_surfaces build/bench/mesh_100k.glb -o mesh.png
 * Exit:         0 written, 1 cannot write, 2 bad usage.
 *
 * GLB (glTF 2.0 binary): a 12-byte header ("glTF", version 2, total length),
 * a JSON chunk (padded with spaces to 4 bytes) and a BIN chunk (padded with
 * zeros) holding float32 positions, uint32 indices and float32 normals,
 * all little-endian.
 */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic.h"
#include "cli.h"
#include "rng.h"
#include "vec3.h"

static const char USAGE[] = "usage: mkmesh N OUT.glb [--shape ball|terrain|ball-on-terrain] [--normals] [--seed S]\n";
static const char HELP[] =
    "Write a test mesh of about N triangles (2 .. 50000000) as binary glTF.\n"
    "\n"
    "  --shape S    ball, terrain or ball-on-terrain (default ball-on-terrain)\n"
    "  --normals    also write vertex normals (area-weighted face normals)\n"
    "  --seed S     the waves' seed (default 1)\n"
    "  --help       this text\n"
    "\n"
    "Prints the file's triangle and vertex counts.  Exit status: 0 written, 1 cannot write, 2 usage error.\n";

static const double PI = 3.14159265358979323846;

/* ---------------------------------------------------------------- the mesh */

typedef struct {
    float *pos;     /* 3 a vertex */
    uint32_t *idx;  /* 3 a triangle */
    long nverts, ntris;
} mesh;

static void add_vertex(mesh *m, vec3 p)
{
    float *v = m->pos + 3 * m->nverts++;
    v[0] = (float)p.x;
    v[1] = (float)p.y;
    v[2] = (float)p.z;
}

static vec3 vertex(const mesh *m, uint32_t i)
{
    return v3(m->pos[3 * i], m->pos[3 * i + 1], m->pos[3 * i + 2]);
}

/* A triangle wound counter-clockwise seen from the side `out` points to. */
static void add_triangle(mesh *m, uint32_t a, uint32_t b, uint32_t c, vec3 out)
{
    vec3 n = v3_cross(v3_sub(vertex(m, b), vertex(m, a)), v3_sub(vertex(m, c), vertex(m, a)));
    uint32_t *t = m->idx + 3 * m->ntris++;
    t[0] = a;
    t[1] = v3_dot(n, out) >= 0 ? b : c;
    t[2] = v3_dot(n, out) >= 0 ? c : b;
}

/* Two triangles for each cell of a (g+1) x (g+1) vertex grid starting at
 * vertex `first`, row by row. */
static void add_grid_cells(mesh *m, long first, int g, vec3 (*outward)(vec3 p))
{
    for (int j = 0; j < g; j++)
        for (int i = 0; i < g; i++) {
            uint32_t a = (uint32_t)(first + (long)j * (g + 1) + i), b = a + 1, c = a + (uint32_t)(g + 1), d = c + 1;
            vec3 centre = v3_scale(v3_add(vertex(m, a), vertex(m, d)), 0.5);
            add_triangle(m, a, b, d, outward(centre));
            add_triangle(m, a, d, c, outward(centre));
        }
}

/* ---------------------------------------------------------------- waves */

#define NWAVES 12
typedef struct {
    vec3 dir[NWAVES];
    double freq[NWAVES], phase[NWAVES], amp[NWAVES];
} waves;

/* Plane waves of random direction and frequency, the amplitudes falling
 * with the frequency (a rough, hilly surface rather than noise). */
static waves make_waves(uint64_t seed, uint64_t stream, bool planar, double low, double high, double total)
{
    waves w;
    rng g;
    rng_seed(&g, seed, stream);
    double sum = 0;
    for (int k = 0; k < NWAVES; k++) {
        double z = planar ? 0 : 1 - 2 * rng_uniform(&g), phi = 2 * PI * rng_uniform(&g), r = sqrt(1 - z * z);
        w.dir[k] = planar ? v3(cos(phi), 0, sin(phi)) : v3(r * cos(phi), r * sin(phi), z);
        w.freq[k] = low * pow(high / low, rng_uniform(&g));
        w.phase[k] = 2 * PI * rng_uniform(&g);
        w.amp[k] = 1 / w.freq[k];
        sum += w.amp[k];
    }
    for (int k = 0; k < NWAVES; k++)
        w.amp[k] *= total / sum; /* |height| <= total */
    return w;
}

static double wave_height(const waves *w, vec3 p)
{
    double h = 0;
    for (int k = 0; k < NWAVES; k++)
        h += w->amp[k] * sin(w->freq[k] * v3_dot(w->dir[k], p) + w->phase[k]);
    return h;
}

/* ---------------------------------------------------------------- shapes */

static vec3 g_ball_centre;
static vec3 away_from_centre(vec3 p) { return v3_sub(p, g_ball_centre); }
static vec3 up(vec3 p) { (void)p; return v3(0, 1, 0); }

/* A cube sphere: each face's grid warped by tan so that the cells come out
 * of nearly equal area on the sphere, then displaced along the radius. */
static void add_ball(mesh *m, int g, vec3 centre, double radius, const waves *w)
{
    static const int AXES[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 2, 0}, {1, 0, 2}, {2, 0, 1}, {2, 1, 0}};
    g_ball_centre = centre;
    for (int f = 0; f < 6; f++) {
        long first = m->nverts;
        double side = f % 2 ? -1 : 1;
        for (int j = 0; j <= g; j++)
            for (int i = 0; i <= g; i++) {
                double c[3];
                c[AXES[f][0]] = tan(PI / 4 * (2.0 * i / g - 1));
                c[AXES[f][1]] = tan(PI / 4 * (2.0 * j / g - 1));
                c[AXES[f][2]] = side;
                vec3 u = v3_normalize(v3(c[0], c[1], c[2]));
                add_vertex(m, v3_add(centre, v3_scale(u, radius * (1 + wave_height(w, u)))));
            }
        add_grid_cells(m, first, g, away_from_centre);
    }
}

static void add_terrain(mesh *m, int g, double half, const waves *w)
{
    long first = m->nverts;
    for (int j = 0; j <= g; j++)
        for (int i = 0; i <= g; i++) {
            vec3 p = v3(half * (2.0 * i / g - 1), 0, half * (2.0 * j / g - 1));
            p.y = wave_height(w, p);
            add_vertex(m, p);
        }
    add_grid_cells(m, first, g, up);
}

typedef enum { SHAPE_BALL, SHAPE_TERRAIN, SHAPE_BOTH } shape;
static const char *const SHAPE_NAMES[] = {"ball", "terrain", "ball-on-terrain"};

/* Grid sizes for about n triangles: a ball has 12 g^2, a terrain 2 g^2. */
static int grid_for(long n, int per_cell)
{
    long g = lround(sqrt((double)n / per_cell));
    return g < 1 ? 1 : (int)g;
}

static int make_mesh(long n, shape sh, uint64_t seed, mesh *m)
{
    int gb = sh == SHAPE_BALL ? grid_for(n, 12) : grid_for(n / 2, 12);
    int gt = sh == SHAPE_TERRAIN ? grid_for(n, 2) : grid_for(n - n / 2, 2);
    long verts = 0, tris = 0;
    if (sh != SHAPE_TERRAIN) {
        verts += 6L * (gb + 1) * (gb + 1);
        tris += 12L * gb * gb;
    }
    if (sh != SHAPE_BALL) {
        verts += (long)(gt + 1) * (gt + 1);
        tris += 2L * gt * gt;
    }
    *m = (mesh){0};
    m->pos = malloc(3 * sizeof *m->pos * (size_t)verts);
    m->idx = malloc(3 * sizeof *m->idx * (size_t)tris);
    if (!m->pos || !m->idx)
        return 1;
    /* Terrain over [-2, 2]^2 with hills of +-0.25; a ball of radius 0.7
     * (+-12%) resting on it. */
    waves hills = make_waves(seed, 1, true, 1.5, 12, 0.25);
    waves bumps = make_waves(seed, 2, false, 3, 30, 0.12);
    if (sh == SHAPE_BALL)
        add_ball(m, gb, v3(0, 0, 0), 1, &bumps);
    if (sh == SHAPE_TERRAIN)
        add_terrain(m, gt, 2, &hills);
    if (sh == SHAPE_BOTH) {
        add_terrain(m, gt, 2, &hills);
        add_ball(m, gb, v3(0, wave_height(&hills, v3(0, 0, 0)) + 0.7, 0), 0.7, &bumps);
    }
    return 0;
}

/* Vertex normals: the sum of the faces' cross products (area-weighted). */
static float *make_normals(const mesh *m)
{
    double *acc = calloc(3 * (size_t)m->nverts, sizeof *acc);
    float *nrm = malloc(3 * sizeof *nrm * (size_t)m->nverts);
    if (!acc || !nrm) {
        free(acc);
        free(nrm);
        return NULL;
    }
    for (long t = 0; t < m->ntris; t++) {
        const uint32_t *v = m->idx + 3 * t;
        vec3 n = v3_cross(v3_sub(vertex(m, v[1]), vertex(m, v[0])), v3_sub(vertex(m, v[2]), vertex(m, v[0])));
        for (int k = 0; k < 3; k++) {
            acc[3 * v[k]] += n.x;
            acc[3 * v[k] + 1] += n.y;
            acc[3 * v[k] + 2] += n.z;
        }
    }
    for (long i = 0; i < m->nverts; i++) {
        vec3 n = v3(acc[3 * i], acc[3 * i + 1], acc[3 * i + 2]);
        n = v3_length(n) > 0 ? v3_normalize(n) : v3(0, 1, 0);
        nrm[3 * i] = (float)n.x;
        nrm[3 * i + 1] = (float)n.y;
        nrm[3 * i + 2] = (float)n.z;
    }
    free(acc);
    return nrm;
}

/* ---------------------------------------------------------------- GLB */

static void put_u32(FILE *fp, uint32_t u)
{
    unsigned char b[4] = {(unsigned char)u, (unsigned char)(u >> 8), (unsigned char)(u >> 16), (unsigned char)(u >> 24)};
    fwrite(b, 1, 4, fp);
}

static void put_floats(FILE *fp, const float *f, long n)
{
    for (long i = 0; i < n; i++) {
        uint32_t u;
        memcpy(&u, &f[i], sizeof u);
        put_u32(fp, u);
    }
}

static int write_glb(const char *path, const mesh *m, const float *normals, char *err, size_t errlen)
{
    /* The binary chunk: positions, indices, normals (each a multiple of 4 bytes). */
    uint64_t pos_bytes = 12 * (uint64_t)m->nverts, idx_bytes = 12 * (uint64_t)m->ntris;
    uint64_t nrm_bytes = normals ? pos_bytes : 0, bin_bytes = pos_bytes + idx_bytes + nrm_bytes;
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (long i = 0; i < m->nverts; i++)
        for (int k = 0; k < 3; k++) {
            lo[k] = m->pos[3 * i + k] < lo[k] ? m->pos[3 * i + k] : lo[k];
            hi[k] = m->pos[3 * i + k] > hi[k] ? m->pos[3 * i + k] : hi[k];
        }
    char nrm_view[128] = "", nrm_accessor[128] = "";
    if (normals) {
        snprintf(nrm_view, sizeof nrm_view, ",{\"buffer\":0,\"byteOffset\":%llu,\"byteLength\":%llu,\"target\":34962}",
                 (unsigned long long)(pos_bytes + idx_bytes), (unsigned long long)nrm_bytes);
        snprintf(nrm_accessor, sizeof nrm_accessor,
                 ",{\"bufferView\":2,\"componentType\":5126,\"count\":%ld,\"type\":\"VEC3\"}", m->nverts);
    }
    /* A camera that fills the picture with the mesh (the view a renderer
     * picks for a file without one shows it small, and a benchmark of
     * primary rays would time mostly misses): from above and in front,
     * 0.8 box diagonals from the box's centre, looking down by 36.87
     * degrees (a node turned about x: the lens looks down the node's -z). */
    double c[3], diag = 0;
    for (int k = 0; k < 3; k++) {
        c[k] = 0.5 * ((double)lo[k] + hi[k]);
        diag += ((double)hi[k] - lo[k]) * ((double)hi[k] - lo[k]);
    }
    diag = sqrt(diag);
    const double back[3] = {0, 0.6, 0.8}, tilt = -atan2(0.6, 0.8);
    char json[4096];
    int n = snprintf(
        json, sizeof json,
        "{\"asset\":{\"version\":\"2.0\",\"generator\":\"mkmesh (rtbench)\"},\"scene\":0,\"scenes\":[{\"nodes\":[0,1]}],"
        "\"nodes\":[{\"mesh\":0,\"name\":\"mkmesh\"},{\"camera\":0,\"name\":\"view\","
        "\"translation\":[%.9g,%.9g,%.9g],\"rotation\":[%.9g,0,0,%.9g]}],"
        "\"cameras\":[{\"type\":\"perspective\",\"perspective\":{\"yfov\":0.8,\"aspectRatio\":1,\"znear\":0.01}}],"
        "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.8,0.7,0.5,1]}}],"
        "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0%s},\"indices\":1,\"material\":0,\"mode\":4}]}],"
        "\"buffers\":[{\"byteLength\":%llu}],"
        "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":%llu,\"target\":34962},"
        "{\"buffer\":0,\"byteOffset\":%llu,\"byteLength\":%llu,\"target\":34963}%s],"
        "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":%ld,\"type\":\"VEC3\","
        "\"min\":[%.9g,%.9g,%.9g],\"max\":[%.9g,%.9g,%.9g]},"
        "{\"bufferView\":1,\"componentType\":5125,\"count\":%ld,\"type\":\"SCALAR\"}%s]}",
        c[0] + 0.8 * diag * back[0], c[1] + 0.8 * diag * back[1], c[2] + 0.8 * diag * back[2], sin(tilt / 2),
        cos(tilt / 2), normals ? ",\"NORMAL\":2" : "", (unsigned long long)bin_bytes, (unsigned long long)pos_bytes,
        (unsigned long long)pos_bytes, (unsigned long long)idx_bytes, nrm_view, m->nverts, lo[0], lo[1], lo[2],
        hi[0], hi[1], hi[2], 3 * m->ntris, nrm_accessor);
    if (n < 0 || (size_t)n >= sizeof json) {
        snprintf(err, errlen, "%s: the JSON chunk does not fit", path);
        return 1;
    }
    uint32_t json_len = (uint32_t)((n + 3) & ~3);
    uint64_t total = 12 + 8 + json_len + 8 + bin_bytes;
    if (total > UINT32_MAX) {
        snprintf(err, errlen, "%s: %llu bytes is more than a GLB file can hold", path, (unsigned long long)total);
        return 1;
    }
    atomic_file af;
    if (atomic_open(&af, path, err, errlen) != 0)
        return 1;
    put_u32(af.fp, 0x46546C67u); /* "glTF" */
    put_u32(af.fp, 2);
    put_u32(af.fp, (uint32_t)total);
    put_u32(af.fp, json_len);
    put_u32(af.fp, 0x4E4F534Au); /* "JSON" */
    fwrite(json, 1, (size_t)n, af.fp);
    for (uint32_t k = (uint32_t)n; k < json_len; k++)
        fputc(' ', af.fp);
    put_u32(af.fp, (uint32_t)bin_bytes);
    put_u32(af.fp, 0x004E4942u); /* "BIN\0" */
    put_floats(af.fp, m->pos, 3 * m->nverts);
    for (long i = 0; i < 3 * m->ntris; i++)
        put_u32(af.fp, m->idx[i]);
    if (normals)
        put_floats(af.fp, normals, 3 * m->nverts);
    return atomic_commit(&af, err, errlen);
}

/* ---------------------------------------------------------------- main */

static const cli_tool TOOL = {"mkmesh", USAGE, HELP};

int main(int argc, char **argv)
{
    /* ---------------------------------------------------------------- Setup */
    const char *out = NULL;
    long n = -1, seed = 1;
    shape sh = SHAPE_BOTH;
    bool with_normals = false;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i], *value;
        bool missing = false;
        int done;
        if (strcmp(arg, "--normals") == 0) {
            with_normals = true;
        } else if ((value = cli_option_value(argc, argv, &i, "--shape", &missing))) {
            int k = 0;
            while (k < 3 && strcmp(value, SHAPE_NAMES[k]) != 0)
                k++;
            if (k == 3)
                return cli_tool_usage_error(&TOOL, "--shape wants ball, terrain or ball-on-terrain, not ", value);
            sh = (shape)k;
        } else if ((value = cli_option_value(argc, argv, &i, "--seed", &missing))) {
            if (!cli_parse_long(value, 0, INT32_MAX, &seed))
                return cli_tool_usage_error(&TOOL, "--seed wants a whole number, not ", value);
        } else if ((done = cli_tool_other(&TOOL, arg, missing)) >= 0) {
            return done;
        } else if (n < 0) {
            if (!cli_parse_long(arg, 2, 50000000, &n))
                return cli_tool_usage_error(&TOOL, "N wants a triangle count 2..50000000, not ", arg);
        } else if (!out) {
            out = arg;
        } else {
            return cli_tool_usage_error(&TOOL, "too many arguments: ", arg);
        }
    }
    if (n < 0 || !out)
        return cli_tool_usage_error(&TOOL, "N and OUT.glb are needed", "");

    /* ---------------------------------------------------------------- Make and write */
    mesh m;
    float *normals = NULL;
    char err[1024];
    int status = make_mesh(n, sh, (uint64_t)seed, &m) != 0 || (with_normals && !(normals = make_normals(&m)));
    if (status != 0)
        fprintf(stderr, "mkmesh: out of memory for %ld triangles\n", n);
    else if ((status = write_glb(out, &m, normals, err, sizeof err)) != 0)
        fprintf(stderr, "%s\n", err);
    else
        printf("%s: %ld triangles, %ld vertices (%s)\n", out, m.ntris, m.nverts, SHAPE_NAMES[sh]);

    /* ---------------------------------------------------------------- Cleanup */
    free(m.pos);
    free(m.idx);
    free(normals);
    return status;
}
