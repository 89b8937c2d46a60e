/* put() on the host: standard output. */
#include <stdio.h>

void put(const char* text);
void put(const char* text) { fputs(text, stdout); }
