#version 450 core
// Shadow pass: depth is all it writes.
void main() {}
