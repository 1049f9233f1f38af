/*
 * install_dir.h: where the installed FDC library (share/fdc/lib) is,
 * found from the installed binary's own location, so that an installation
 * moved to another prefix, or made with `cmake --install --prefix DIR`
 * into a prefix other than the configured one, still finds its library.
 */
#ifndef FDC_INSTALL_DIR_H
#define FDC_INSTALL_DIR_H

/* The installed library directory, or NULL when this program does not run
   from an installation (a build tree, say). The string is static. */
const char *fdc_installed_lib_dir(void);

#endif
