// SPDX-License-Identifier: GPL-3.0-or-later
// A shared library named like a plugin (libsudodem_notaplugin.so) but without a
// SudoDEM manifest: the plugin loader must refuse it with a clear message.
extern "C" int sudodem_errors_not_a_plugin() { return 42; }
