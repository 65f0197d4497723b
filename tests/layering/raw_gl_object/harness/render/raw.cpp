// A made-up file that breaks the ownership rule (never compiled): the check
// must name this line (CTest test gl.owners-detects-a-raw-object).
void leak() {
  GLuint texture = 0;
  glGenTextures(1, &texture);
}
