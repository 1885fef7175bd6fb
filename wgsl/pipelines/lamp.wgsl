// The lamp: a small cube at the light's position drawn in its own constant colour, with shaders of
// its own so that no change to the lighting shaders touches it (the lecture's "A Lighting Scene").
// It reads the same vertex buffer as the lit object (position @location(0), stride 6 floats) and
// ignores the normals. The colour is a pipeline constant, white unless set, and the pixel's value
// as in the lecture: under CANDELA_SRGB_TARGET (a target that encodes sRGB) it is handed through
// candela::transfer::srgb_to_linear.

#import candela::scene::{Camera, Model}
#ifdef CANDELA_SRGB_TARGET
#import candela::transfer::srgb_to_linear
#endif // CANDELA_SRGB_TARGET

@group(0) @binding(0) var<uniform> camera: Camera;
@group(1) @binding(1) var<uniform> model: Model;

@id(0) override lamp_red: f32 = 1.0;
@id(1) override lamp_green: f32 = 1.0;
@id(2) override lamp_blue: f32 = 1.0;

@vertex
fn vs_main(@location(0) position: vec3<f32>) -> @builtin(position) vec4<f32> {
    return camera.view_proj * model.model * vec4<f32>(position, 1.0);
}

@fragment
fn fs_main() -> @location(0) vec4<f32> {
    let color = vec3<f32>(lamp_red, lamp_green, lamp_blue);
#ifdef CANDELA_SRGB_TARGET
    return vec4<f32>(srgb_to_linear(color), 1.0);
#else
    return vec4<f32>(color, 1.0);
#endif // CANDELA_SRGB_TARGET
}
