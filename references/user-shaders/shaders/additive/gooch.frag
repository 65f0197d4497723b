#version 330 core
// A scene-graph engine's Gooch material: SIG98 eq. 3 for the tone,
//   kcool = (0, 0, b) + alpha * kd,  kwarm = (y, y, 0) + beta * kd,
//   tone = mix(kcool, kwarm, (1 + n.s) / 2),
// and the Phong highlight ks * (r.v)^shininess ADDED to it, only where the
// surface faces the light (n.s > 0); the framebuffer clamps the sum. This
// is how the most used engine materials write the model (gooch's
// `highlight = "additive"`), not SIG98's blend towards white.
in vec3 worldPosition;
in vec3 worldNormal;

out vec4 fragColor;

uniform vec3 eyePosition;
uniform vec3 lightDirection;  // world space, towards the light

uniform vec3 kd;
uniform float ks;
uniform vec3 kblue;
uniform vec3 kyellow;
uniform float alpha;
uniform float beta;
uniform float shininess;

vec3 goochModel(const in vec3 pos, const in vec3 n)
{
    vec3 kcool = clamp(kblue + alpha * kd, 0.0, 1.0);
    vec3 kwarm = clamp(kyellow + beta * kd, 0.0, 1.0);

    vec3 s = normalize(lightDirection);
    float sDotN = dot(s, n);
    float specular = 0.0;
    if (sDotN > 0.0) {
        vec3 v = normalize(eyePosition - pos);
        vec3 r = reflect(-s, n);
        specular = pow(max(dot(r, v), 0.0), shininess);
    }
    float t = (1.0 + sDotN) / 2.0;
    return mix(kcool, kwarm, t) + vec3(ks * specular);
}

void main()
{
    fragColor = vec4(goochModel(worldPosition, normalize(worldNormal)), 1.0);
}
