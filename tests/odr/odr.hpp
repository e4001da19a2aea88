#pragma once

double rollkin_odr_a();
double rollkin_odr_b();
