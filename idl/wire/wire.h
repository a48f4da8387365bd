// Umbrella header of aeromu::wire (for users; the library includes the parts).
#pragma once

#include "idl/wire/dds_error.h"
#include "idl/wire/entity.h"
#include "idl/wire/participant.h"
#include "idl/wire/qos.h"
#include "idl/wire/topic.h"
#include "idl/wire/values.h"
#include "idl/wire/waitset.h"
