# Transports on one I/O thread (Boost.Asio, header-only). Its public headers hold nothing of
# Boost, so Boost is a private dependency.
aerie_add_library(io SOURCES url.cpp DEPS aerie_base)

aerie_add_test(aerie_io_tests SOURCES test/url_test.cpp DEPS aerie_io)
