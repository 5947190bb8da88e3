#pragma once
// Plugins are built with hidden symbol visibility; the framework's types that cross the plugin
// boundary keep default visibility so that their type information is one and the same in the host
// and in every plugin (an exception thrown in a plugin is caught by type in the host).

#define COLUMBA_EXPORT __attribute__((visibility("default")))
