// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#if defined(_WIN32)
#if defined(PCL_UFM_BUILDING_LIBRARY)
#define PCL_UFM_EXPORT __declspec(dllexport)
#else
#define PCL_UFM_EXPORT __declspec(dllimport)
#endif
#else
#define PCL_UFM_EXPORT __attribute__((visibility("default")))
#endif
