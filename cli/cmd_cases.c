/* tpjb cases [show NAME] */
#include <stdio.h>
#include <string.h>

#include "cli.h"

int cmd_cases(int argc, char **argv) {
  if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
    printf("usage: tpjb cases            list the built-in cases\n"
           "       tpjb cases show NAME  print a built-in case as YAML\n");
    return EXIT_OK;
  }
  if (argc == 1) {
    int w = 0; /* the longest name's width: the descriptions in one column */
    for (int i = 0; i < tpjb_io_builtin_count(); i++)
      if ((int)strlen(tpjb_io_builtin_name(i)) > w) w = (int)strlen(tpjb_io_builtin_name(i));
    for (int i = 0; i < tpjb_io_builtin_count(); i++)
      printf("%-*s  %s%s\n", w, tpjb_io_builtin_name(i),
             tpjb_io_builtin_description(i),
             strcmp(tpjb_io_builtin_name(i), TPJB_IO_DEFAULT_CASE) ? ""
                                                                   : " (default)");
    return EXIT_OK;
  }
  if (argc == 3 && !strcmp(argv[1], "show")) {
    const char *text = tpjb_io_builtin_text(argv[2]);
    if (!text) {
      fprintf(stderr, "tpjb cases show: unknown case '%s' (see tpjb cases)\n",
              argv[2]);
      return EXIT_USAGE;
    }
    fputs(text, stdout);
    return EXIT_OK;
  }
  fprintf(stderr, "usage: tpjb cases [show NAME]\n");
  return EXIT_USAGE;
}
