"""rollkin.yade: placeholder (see docs/python.md)."""
