# MAVLink v1/v2 codec for the common messages aerie speaks; no links (those are io
# transports), no simulation. Depends on base only.
aerie_add_library(mavlink SOURCES codec.cpp DEPS aerie_base)
