#version 330 core
// An engine's one material shader, compiled once per variant with #defines
// written after the #version line (as Magnum compiles Phong.frag):
//   LIGHT_COUNT n   the size of the light array; the engine always sets it
//   COOL_TO_WARM    the cool-to-warm tone of Gooch et al. (SIG98 eq. 3), its
//                   highlights blended towards white, instead of Phong's
//                   ambient + diffuse + specular (SIG98 section 4.1)
#ifndef LIGHT_COUNT
#error "the engine sets LIGHT_COUNT (gooch shader-info -D LIGHT_COUNT=1)"
#endif

uniform vec3 lightDirections[LIGHT_COUNT];  // eye space, towards each light
uniform vec3 diffuseColor;
uniform float specularStrength;
uniform float shininess;
#ifdef COOL_TO_WARM
uniform float coolBlue;    // b
uniform float warmYellow;  // y
uniform float coolMix;     // alpha: the share of the diffuse colour in the cool end
uniform float warmMix;     // beta: the same in the warm end
#else
uniform float ambientStrength;
#endif

in vec3 transformedNormal;
in vec3 cameraDirection;

out vec4 fragmentColor;

float specular(vec3 N, vec3 L, vec3 V) {
    float rv = max(0.0, dot(reflect(-L, N), V));
    return rv > 0.0 ? specularStrength * pow(rv, shininess) : 0.0;
}

void main() {
    vec3 N = normalize(transformedNormal);
    vec3 V = normalize(cameraDirection);
#ifdef COOL_TO_WARM
    // The tone follows the key light (the first); every light adds a highlight.
    vec3 cool = clamp(vec3(0.0, 0.0, coolBlue) + coolMix * diffuseColor, 0.0, 1.0);
    vec3 warm = clamp(vec3(warmYellow, warmYellow, 0.0) + warmMix * diffuseColor, 0.0, 1.0);
    float t = 0.5 * (1.0 + dot(N, normalize(lightDirections[0])));
    vec3 color = t * warm + (1.0 - t) * cool;
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        color += specular(N, normalize(lightDirections[i]), V) * (vec3(1.0) - color);
    }
#else
    vec3 color = ambientStrength * diffuseColor;
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        vec3 L = normalize(lightDirections[i]);
        color += diffuseColor * max(0.0, dot(N, L)) + vec3(specular(N, L, V));
    }
#endif
    fragmentColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
