// Density pass, fragment stage: each counted particle adds one to its cell (blended ONE, ONE into a half-float
// target, exact to 2048 per cell). Needs nothing defined before it.
out vec4 out_count;

void main() {
  out_count = vec4(1.0);
}
