// Shadow map pass, fragment stage: only the depth is written.
#version 330 core

void main() {}
