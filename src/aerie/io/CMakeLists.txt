# Transports on one I/O thread (Boost.Asio, header-only). Its public headers hold nothing of
# Boost, so Boost is a private dependency.
aerie_add_library(io SOURCES
  url.cpp transport.cpp io_service.cpp channel.cpp udp.cpp tcp.cpp serial.cpp serial_port.cpp
  DEPS aerie_base Threads::Threads)
target_link_libraries(aerie_io PRIVATE Boost::headers)

aerie_add_test(aerie_io_tests SOURCES
  test/url_test.cpp test/udp_test.cpp test/tcp_test.cpp test/serial_test.cpp
  test/send_queue_test.cpp
  DEPS aerie_io PREFIX io)
