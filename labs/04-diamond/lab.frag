// Lab 4 main fragment shader (provided). Calls your functions in
// diamond.glsl, and lab 3's in 03-mirror/mirror.glsl, by lecture step:
//   1 the refracted eye ray v' as a colour: refractLecture
//   2 the lecture's diamond: v' meets the pictures (the ray never leaves)
//   3 leaving the stone: sphereExit or planeExit, then refractLecture out;
//     a ray totally reflected inside shows TRAPPED_COLOR
//   4 bounces inside: reflectInside, up to `bounces` times
//   5 Fresnel: the mirror (lab 3's reflectEye) and the stone, weighed by
//     schlick in fresnelMix
//   6 |schlick - fresnelExact| times diffGain
//   7 the full stone: bounces, Fresnel (`fresnel`) and dispersion
//     (`dispersion`: each channel its own index from diamondIndex)
//
// Each step is its own program, compiled with "#define STEP n" and the
// scene's choices: PICTURES k, FACETED (any mesh but a sphere, whose FACETS
// planes are the uniform facets), FRESNEL and DISPERSION.
in vec3 pModel;
in vec3 nModel;
out vec4 outColor;

uniform mat4 model2world;
uniform vec3 eyeModel;  // the eye, in this object's model space
uniform float index;    // the stone's index of refraction
uniform float diffGain;
// Loop bounds as uniforms, not constants: the compiler then keeps one copy of
// each loop's body (with pictureSeen's six pictures inside) instead of
// unrolling it, which makes step 7 compile several times faster on llvmpipe.
uniform float bounces;     // how often a ray may reflect inside (steps 4, 5 and 7)
uniform int channelCount;  // 3: red, green and blue
uniform int pictureCount;  // the scene's pictures, PICTURES

// The pictures as the scene hangs them, in world space (as in lab 3).
// At most MOST_PICTURES of them (labs/03-mirror/pictures.h), one sampler each.
#if MOST_PICTURES != 6
#error "lab.frag declares the samplers picture0 .. picture5, one per picture: as many as MOST_PICTURES"
#endif
uniform vec3 pictureOrigin[MOST_PICTURES], pictureAxisX[MOST_PICTURES], pictureAxisY[MOST_PICTURES];
uniform vec2 pictureSize[MOST_PICTURES];
uniform sampler2D picture0, picture1, picture2, picture3, picture4, picture5;

#if FACETED
uniform vec4 facets[FACETS];  // the stone's planes: dot(xyz, x) = w, xyz outward
#endif

mat4 modelToPicture(int k) {
    mat4 toPicture = world2picture(pictureOrigin[k], pictureAxisX[k], pictureAxisY[k], pictureSize[k].x,
                                   pictureSize[k].y);
    return model2picture(toPicture, model2world);
}

// What the ray p + s d sees: the nearest picture it meets (lab 3's step 7).
// The pictures are tried in a loop to `pictureCount`, a uniform, so the
// compiler keeps one copy of the intersection; GLSL 3.30 indexes samplers by
// constants only, so the lookup picks its sampler after the loop.
vec4 pictureSeen(vec3 p, vec3 d) {
    float best = -1.0;
    int seen = -1;
    vec2 seenXY = vec2(0.0);
    for (int k = 0; k < pictureCount; ++k) {
        vec2 xy;
        float s = intersectPicture(p, d, modelToPicture(k), xy);
        if (nearer(s, best)) {
            best = s;
            seen = k;
            seenXY = xy;
        }
    }
    if (seen < 0) return MIRROR_BACKGROUND;
#if PICTURES > 1
    if (seen == 1) return pictureColor(picture1, seenXY);
#endif
#if PICTURES > 2
    if (seen == 2) return pictureColor(picture2, seenXY);
#endif
#if PICTURES > 3
    if (seen == 3) return pictureColor(picture3, seenXY);
#endif
#if PICTURES > 4
    if (seen == 4) return pictureColor(picture4, seenXY);
#endif
#if PICTURES > 5
    if (seen == 5) return pictureColor(picture5, seenXY);
#endif
    return pictureColor(picture0, seenXY);
}

#if STEP >= 3 && STEP != 6
// Where the ray p + s d, inside the stone, reaches its surface: s, and the
// outward normal there. The stone is convex, so that is the nearest plane
// the ray heads out of; the sphere's far side has its normal along the point.
float exitStone(vec3 p, vec3 d, out vec3 nOut) {
#if FACETED
    float best = -1.0;
    // A ray inside a closed stone heads out of some plane; only a wrong
    // planeExit finds none, and then the ray goes straight on.
    nOut = -d;
    for (int i = 0; i < FACETS; ++i) {
        // The first plane the ray crosses is where it leaves a convex
        // stone: lab 3's nearer decides, as it does between pictures.
        float s = planeExit(p, d, facets[i]);
        if (nearer(s, best)) {
            best = s;
            nOut = facets[i].xyz;
        }
    }
    return max(best, 0.0);
#else
    float s = max(sphereExit(p, d), 0.0);
    nOut = normalize(p + s * d);
    return s;
#endif
}

// Where the refracted ray d from p leaves the stone, as p and d: where it
// first meets the surface inside the critical angle. It reflects inside
// each time it does not, `bounces` times at most (step 3: never); false if
// still trapped.
bool leaveStone(inout vec3 p, inout vec3 d, float eta) {
    int bounceLimit = STEP == 3 ? 0 : int(bounces + 0.5);
    for (int bounce = 0; bounce <= bounceLimit; ++bounce) {
        vec3 nOut;
        p += exitStone(p, d, nOut) * d;
        // From inside, looking back along -d: light is eta times faster outside.
        vec3 leaving = refractLecture(-d, nOut, eta);
        if (leaving != vec3(0.0)) {
            d = leaving;
            return true;
        }
        d = reflectInside(d, nOut);
    }
    return false;
}

// What the eye sees through the stone at p, for an index eta.
vec4 throughStone(vec3 p, vec3 n, vec3 v, float eta) {
    vec3 d = refractLecture(v, n, 1.0 / eta);
    // Only a stone less dense than air (a bubble) turns a ray away at entry:
    // there it is a mirror.
    if (d == vec3(0.0))
        d = reflectEye(n, v);
    else if (!leaveStone(p, d, eta))
        return TRAPPED_COLOR;
    return pictureSeen(p, d);
}

// The stone, weighed against the mirror by Fresnel where the step asks.
vec4 stoneColor(vec3 p, vec3 n, vec3 v, float eta, vec4 mirror) {
    vec4 through = throughStone(p, n, v, eta);
#if FRESNEL
    return fresnelMix(through, mirror, schlick(dot(n, v), 1.0 / eta));
#else
    return through;
#endif
}
#endif

void main() {
#if defined(GBUFFER_POSITION) || defined(GBUFFER_NORMAL)
    // For the grader's double-precision reference: the point or the normal
    // exactly as the rasterizer interpolated them, alpha 2 where covered.
#ifdef GBUFFER_POSITION
    outColor = vec4(pModel, 2.0);
#else
    outColor = vec4(nModel, 2.0);
#endif
#else
    vec3 n = surfaceNormal(nModel);
    vec3 v = unitTowards(pModel, eyeModel);
#if STEP == 1
    outColor = vec4(0.5 + 0.5 * refractLecture(v, n, 1.0 / index), 1.0);
#elif STEP == 2
    outColor = pictureSeen(pModel, refractLecture(v, n, 1.0 / index));
#elif STEP == 6
    float c = dot(n, v);
    outColor = vec4(vec3(min(abs(schlick(c, 1.0 / index) - fresnelExact(c, 1.0 / index)) * diffGain, 1.0)), 1.0);
#else
    // The mirror is the same for every index: looked up once.
#if FRESNEL
    vec4 mirror = pictureSeen(pModel, reflectEye(n, v));
#else
    vec4 mirror = vec4(0.0);
#endif
#if STEP == 7 && DISPERSION
    // The fire: red, green and blue each refracted by diamond's own index
    // at 650, 550 and 450 nm, each channel from its own path.
    // A local colour: GLSL ES (WebGL2) indexes a fragment output by constants only.
    vec4 fire = vec4(1.0);
    for (int ch = 0; ch < channelCount; ++ch) {
        float lambda = ch == 0 ? 0.65 : ch == 1 ? 0.55 : 0.45;
        fire[ch] = stoneColor(pModel, n, v, diamondIndex(lambda), mirror)[ch];
    }
    outColor = fire;
#else
    outColor = stoneColor(pModel, n, v, index, mirror);
#endif
#endif
#endif
}
