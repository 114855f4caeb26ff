// GLSL 3.30 sources of the renderer. The lit vertex shader has variants by
// #define: MESH (a u_model uniform), INSTANCED (per-instance transform and
// colour attributes), SKINNED (MESH + linear blend skinning from a buffer
// texture of 3x4 bone rows). Private to reach::render.
#pragma once

namespace reach::render_detail {

// Attribute locations shared by every VAO and program.
enum Attribute : unsigned {
  kPosition = 0,
  kNormal = 1,
  kColor = 2,
  kBones = 3,
  kWeights = 4,
  kInstanceRow0 = 5,  // rows 0..2 of the instance's rigid 3x4 transform: 5, 6, 7
  kInstanceScale = 8,  // xyz scale, w: 1 lit, 0 unlit
  kInstanceColor = 9,  // sRGB + opacity
};

inline constexpr const char* kLitVertex = R"glsl(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
#ifdef SKINNED
layout(location = 3) in uvec4 a_bones;
layout(location = 4) in vec4 a_weights;
uniform samplerBuffer u_bones;  // three RGBA32F texels (rows of a 3x4 matrix) per bone
uniform int u_bone_base;        // this draw's first bone in the buffer
#endif
#ifdef INSTANCED
layout(location = 5) in vec4 i_row0;
layout(location = 6) in vec4 i_row1;
layout(location = 7) in vec4 i_row2;
layout(location = 8) in vec4 i_scale;
layout(location = 9) in vec4 i_color;
#else
uniform mat4 u_model;
uniform vec4 u_color;
uniform float u_lit;
#endif
uniform mat4 u_view_proj;
uniform mat4 u_light_view_proj;
uniform float u_shadow_normal_offset;  // m: receivers look up the shadow map this far out
uniform vec4 u_clip_plane;             // world; kept where dot(plane, (p, 1)) >= 0, when enabled

out vec3 v_position;
out vec3 v_normal;
out vec4 v_color;
out vec4 v_shadow;
out float v_lit;

vec3 Rows(vec4 r0, vec4 r1, vec4 r2, vec4 p) { return vec3(dot(r0, p), dot(r1, p), dot(r2, p)); }

// sRGB to linear with gamma 2: close to the true curve, and cheap on a
// software rasteriser.
vec3 ToLinear(vec3 c) { return c * c; }

void main() {
  vec3 p = a_position;
  vec3 n = a_normal;
#ifdef SKINNED
  vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
  for (int i = 0; i < 4; ++i) {
    float w = a_weights[i];
    if (w > 0.0) {
      int base = (u_bone_base + int(a_bones[i])) * 3;
      r0 += w * texelFetch(u_bones, base);
      r1 += w * texelFetch(u_bones, base + 1);
      r2 += w * texelFetch(u_bones, base + 2);
    }
  }
  p = Rows(r0, r1, r2, vec4(p, 1.0));
  n = Rows(r0, r1, r2, vec4(n, 0.0));
#endif
#ifdef INSTANCED
  vec3 world = Rows(i_row0, i_row1, i_row2, vec4(p * i_scale.xyz, 1.0));
  // The inverse transpose of rotation * scale is rotation * scale^-1.
  vec3 normal = Rows(i_row0, i_row1, i_row2, vec4(n / i_scale.xyz, 0.0));
  v_color = vec4(ToLinear(a_color * i_color.rgb), i_color.a);
  v_lit = i_scale.w;
#else
  vec3 world = (u_model * vec4(p, 1.0)).xyz;
  vec3 normal = mat3(u_model) * n;
  v_color = vec4(ToLinear(a_color * u_color.rgb), u_color.a);
  v_lit = u_lit;
#endif
  v_position = world;
  v_normal = normal;
  float length_n = length(normal);
  vec3 offset = length_n > 0.0 ? normal * (u_shadow_normal_offset / length_n) : vec3(0.0);
  v_shadow = u_light_view_proj * vec4(world + offset, 1.0);
  gl_ClipDistance[0] = dot(u_clip_plane, vec4(world, 1.0));
  gl_Position = u_view_proj * vec4(world, 1.0);
}
)glsl";

inline constexpr const char* kLitFragment = R"glsl(
in vec3 v_position;
in vec3 v_normal;
in vec4 v_color;  // linear
in vec4 v_shadow;
in float v_lit;

uniform vec3 u_eye;
uniform vec3 u_to_light;  // unit
uniform vec3 u_sun;       // linear
uniform vec3 u_sky;       // linear
uniform vec3 u_ground;    // linear
uniform vec3 u_horizon;   // sRGB
uniform sampler2DShadow u_shadow_map;
uniform int u_shadows;
uniform float u_shadow_texel;  // in shadow-map uv
uniform vec4 u_shadow_rect;    // uv (min x, min y, max x, max y) the casters cover
uniform float u_opacity_scale;
uniform int u_double_sided;
uniform float u_specular;

out vec4 o_color;
)glsl";

// Shared by the lit and floor fragment shaders (after their declarations).
inline constexpr const char* kShadowFunctions = R"glsl(
// Linear to sRGB with gamma 2 (see the vertex shader).
vec3 ToSrgb(vec3 c) { return sqrt(clamp(c, vec3(0.0), vec3(1.0))); }

float Shadow() {
  if (u_shadows == 0) return 1.0;
  vec3 p = v_shadow.xyz / v_shadow.w * 0.5 + 0.5;
  // Outside the casters' rectangle nothing can shadow (nor is the map current there).
  if (p.x <= u_shadow_rect.x || p.y <= u_shadow_rect.y || p.x >= u_shadow_rect.z ||
      p.y >= u_shadow_rect.w || p.z >= 1.0) {
    return 1.0;
  }
  // Four bilinear comparisons: a 4x4 texel percentage-closer filter.
  float d = u_shadow_texel;
  float s = texture(u_shadow_map, vec3(p.xy + vec2(-d, -d), p.z)) +
            texture(u_shadow_map, vec3(p.xy + vec2(d, -d), p.z)) +
            texture(u_shadow_map, vec3(p.xy + vec2(-d, d), p.z)) +
            texture(u_shadow_map, vec3(p.xy + vec2(d, d), p.z));
  return 0.25 * s;
}
)glsl";

inline constexpr const char* kLitMain = R"glsl(
void main() {
  vec3 albedo = v_color.rgb;
  vec3 view = normalize(u_eye - v_position);
  vec3 n = v_normal;
  bool faceted = dot(n, n) < 1e-12;
  if (faceted) n = cross(dFdx(v_position), dFdy(v_position));
  n = normalize(n);
  if ((faceted || u_double_sided != 0) && dot(n, view) < 0.0) n = -n;
  vec3 color = albedo;
  if (v_lit > 0.5) {
    float lit = Shadow();
    float facing = dot(n, u_to_light);
    float diffuse = max(facing, 0.0) * lit;
    vec3 h = normalize(u_to_light + view);
    float specular = facing > 0.0 ? u_specular * pow(max(dot(n, h), 0.0), 48.0) * lit : 0.0;
    vec3 ambient = mix(u_ground, u_sky, 0.5 + 0.5 * n.y);
    color = albedo * (ambient + u_sun * diffuse) + u_sun * specular;
  }
  o_color = vec4(ToSrgb(color), v_color.a * u_opacity_scale);
}
)glsl";

// The floor: a checkerboard lit from straight above its normal, fading into
// the horizon colour with distance. Its own lean shaders: it covers most of
// the image, and a software rasteriser pays per pixel.
inline constexpr const char* kFloorVertex = R"glsl(
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform mat4 u_light_view_proj;
uniform float u_shadow_normal_offset;
out vec3 v_position;
out vec4 v_shadow;
void main() {
  vec3 world = (u_model * vec4(a_position, 1.0)).xyz;
  v_position = world;
  v_shadow = u_light_view_proj * vec4(world + vec3(0.0, u_shadow_normal_offset, 0.0), 1.0);
  gl_Position = u_view_proj * vec4(world, 1.0);
}
)glsl";

inline constexpr const char* kFloorFragment = R"glsl(
in vec3 v_position;
in vec4 v_shadow;
uniform vec3 u_to_light;
uniform vec3 u_sun;
uniform vec3 u_sky;
uniform vec3 u_horizon;  // sRGB
uniform sampler2DShadow u_shadow_map;
uniform int u_shadows;
uniform float u_shadow_texel;
uniform vec4 u_shadow_rect;
uniform vec3 u_floor_a;  // linear
uniform vec3 u_floor_b;  // linear
uniform float u_floor_cell;
uniform vec2 u_floor_centre;
uniform vec2 u_floor_fade;
out vec4 o_color;
)glsl";

inline constexpr const char* kFloorMain = R"glsl(
// Box-filtered checkerboard: no moire toward the horizon.
float Checker(vec2 p) {
  vec2 w = max(fwidth(p), vec2(1e-4));
  vec2 i = 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5) - abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
  return 0.5 - 0.5 * i.x * i.y;
}

void main() {
  vec2 d = v_position.xz - u_floor_centre;
  float fog = smoothstep(u_floor_fade.x, u_floor_fade.y, length(d));
  vec3 albedo = mix(u_floor_a, u_floor_b, Checker(d / u_floor_cell));
  float sun = max(u_to_light.y, 0.0);
  if (fog < 1.0 && sun > 0.0) sun *= Shadow();
  o_color = vec4(mix(ToSrgb(albedo * (u_sky + u_sun * sun)), u_horizon, fog), 1.0);
}
)glsl";

inline constexpr const char* kDepthFragment = R"glsl(
void main() {}
)glsl";

// A full-screen triangle on the far plane, drawn after the opaque items so
// that the depth test leaves only the uncovered pixels to shade; the sky
// gradient comes from the view ray's elevation.
inline constexpr const char* kBackgroundVertex = R"glsl(
uniform mat3 u_ray;  // NDC (x, y, 1) to the world direction of the view ray through it
out vec3 v_ray;      // linear in NDC, hence exact when interpolated
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  v_ray = u_ray * vec3(p, 1.0);
  gl_Position = vec4(p, 1.0, 1.0);
}
)glsl";

inline constexpr const char* kBackgroundFragment = R"glsl(
in vec3 v_ray;
uniform vec3 u_zenith;   // sRGB
uniform vec3 u_horizon;  // sRGB
out vec4 o_color;
void main() {
  float elevation = v_ray.y * inversesqrt(dot(v_ray, v_ray));
  float t = smoothstep(0.0, 0.6, elevation);
  o_color = vec4(mix(u_horizon, u_zenith, sqrt(t)), 1.0);
}
)glsl";

// The multisampled item layer, resolved and laid over the floor and sky:
// premultiplied colour, alpha the coverage.
inline constexpr const char* kCompositeVertex = R"glsl(
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)glsl";

inline constexpr const char* kCompositeFragment = R"glsl(
uniform sampler2DMS u_layer;
uniform int u_samples;
out vec4 o_color;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < u_samples; ++i) sum += texelFetch(u_layer, p, i);
  if (sum.a <= 0.0) discard;  // no item here: the floor and sky stay
  o_color = sum / float(u_samples);
}
)glsl";

// The 2D overlay: pixel positions (y down, as the image rows read back) and
// sRGB colours with opacity, neither lit nor depth-tested.
inline constexpr const char* kOverlayVertex = R"glsl(
layout(location = 0) in vec2 a_position;  // px
layout(location = 2) in vec4 a_color;     // sRGB + opacity
uniform vec2 u_viewport;                  // px
out vec4 v_color;
void main() {
  v_color = a_color;
  // Row 0 is read back first, from the bottom of the framebuffer (NDC y = -1).
  gl_Position = vec4(2.0 * a_position / u_viewport - 1.0, 0.0, 1.0);
}
)glsl";

inline constexpr const char* kOverlayFragment = R"glsl(
in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; }
)glsl";

}  // namespace reach::render_detail
