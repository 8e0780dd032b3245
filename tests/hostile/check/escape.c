/* A target whose child escapes: setsid, then a double fork; the grandchild
 * writes its pid to the file named by argv[1] and sleeps. The target itself
 * answers every request with the single voxel p: a wrong answer, so the
 * check goes on and ends with exit status 1. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int main(int argc, char **argv)
{
    if (argc < 2) return 2;
    pid_t first = fork();
    if (first == 0) {
        setsid();
        if (fork() == 0) {
            FILE *f = fopen(argv[1], "w");
            if (f) { fprintf(f, "%d\n", (int)getpid()); fclose(f); }
            for (;;) sleep(1);
        }
        _exit(0);
    }
    char text[4096];
    while (fgets(text, sizeof text, stdin) != NULL) {
        long long v[16];
        int count = 0;
        char *s = text, *end;
        while (count < 16) {
            long long x = strtoll(s, &end, 10);
            if (end == s) break;
            v[count++] = x;
            s = end;
        }
        int dim = count / 2;
        for (int k = 0; k < dim; k++) printf(k ? " %lld" : "%lld", v[k]);
        putchar('\n');
        fflush(stdout);
    }
    return 0;
}
