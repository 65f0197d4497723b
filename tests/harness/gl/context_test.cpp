// Context creation on every backend, with the GL strings checked.
#include <gtest/gtest.h>

#include "harness/core/error.h"
#include "harness/gl/context.h"
#include "tests/support/gl_test.h"

namespace gooch {
namespace {

class GlContextTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GlContextTest, CreatesCoreProfileWithStrings) {
  std::string why;
  gl::Context* ctx = testing::shared_context(GetParam(), &why);
  if (!ctx) {
    if (testing::running_in_ci()) FAIL() << "CI=true and backend " << GetParam() << " failed: " << why;
    GTEST_SKIP() << "backend " << GetParam() << " unavailable: " << why;
  }
  const gl::ContextInfo& i = ctx->info();
  EXPECT_EQ(i.backend, GetParam());
  EXPECT_GE(i.gl_major * 10 + i.gl_minor, 33) << i.gl_version;
  EXPECT_NE(i.gl_version.find("Core Profile"), std::string::npos) << i.gl_version;
  EXPECT_FALSE(i.gl_renderer.empty());
  EXPECT_FALSE(i.gl_vendor.empty());
  EXPECT_FALSE(i.glsl_version.empty());
  EXPECT_GE(i.max_samples, 1);
  if (GetParam() != "osmesa") {
    EXPECT_FALSE(i.egl_vendor.empty());
    EXPECT_FALSE(i.egl_version.empty());
  }
  if (GetParam() == "egl-device") {
    EXPECT_GE(i.device_index, 0);
    EXPECT_FALSE(i.device_extensions.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(GlBackends, GlContextTest, ::testing::Values("egl-device", "egl-surfaceless", "osmesa"),
                         [](const auto& param_info) {
                           std::string s = param_info.param;
                           for (char& c : s) c = c == '-' ? '_' : c;
                           return s;
                         });

TEST(ContextOptions, UnknownBackendIsAUsageError) {
  gl::ContextOptions o;
  o.backend = "vulkan";
  try {
    gl::create_context(o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::usage);
    EXPECT_NE(std::string(e.what()).find("unknown backend 'vulkan'"), std::string::npos) << e.what();
  }
}

TEST(GlContextErrors, UnknownDeviceIsAUsageError) {
  for (const char* device : {"banana", "99"}) {
    gl::ContextOptions o;
    o.backend = "egl-device";
    o.device = device;
    try {
      gl::create_context(o);
      FAIL() << "expected an error for device " << device;
    } catch (const Error& e) {
      if (e.code() == ExitCode::no_context && !testing::running_in_ci()) GTEST_SKIP() << e.what();
      EXPECT_EQ(e.code(), ExitCode::usage) << e.what();
      EXPECT_NE(std::string(e.what()).find(device), std::string::npos) << e.what();
    }
  }
}

TEST(GlContextErrors, SoftwareDeviceIsFoundByExtension) {
  gl::ContextOptions o;
  o.backend = "egl-device";
  o.device = "software";
  std::unique_ptr<gl::Context> ctx;
  try {
    ctx = gl::create_context(o);
  } catch (const Error& e) {
    if (!testing::running_in_ci()) GTEST_SKIP() << e.what();
    FAIL() << e.what();
  }
  const auto& ext = ctx->info().device_extensions;
  EXPECT_NE(std::find(ext.begin(), ext.end(), "EGL_MESA_device_software"), ext.end());
  EXPECT_NE(ctx->info().gl_renderer.find("llvmpipe"), std::string::npos) << ctx->info().gl_renderer;
}

}  // namespace
}  // namespace gooch
