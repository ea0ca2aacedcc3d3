"""Host-side pieces of the capture examples: the IOD capture law (law.py,
shared by examples/iod_capture.py and the campaigns) and the campaign runner
of examples/campaign.py (spec, scene, run, store, execute, analyse)."""
