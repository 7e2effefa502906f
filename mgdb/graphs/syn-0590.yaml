id: syn-0590
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.19273621316127781, volume: 0.09794786466999444,
  height: 0.7208333333333332}
- {id: 1, label: BODY, length: 0.021910636556975328, volume: 0.020521353300055462,
  height: 0.7708333333333333}
- {id: 2, label: HEAD_UPARM, length: 0.08951452750220167, volume: 0.1559622850804215,
  height: 0.8958333333333334}
- {id: 3, label: LEG_B, length: 0.25900495210152263, volume: 0.23738214087631723,
  height: 0.27789069557362245}
- {id: 4, label: LOWBODY, length: 0.08184787837141946, volume: 0.1651691625069329,
  height: 0.6590608465608466}
- {id: 5, label: ARM_A, length: 0.09186587914464522, volume: 0.09217970049916804,
  height: 0.7181372549019607}
- {id: 6, label: LEG_A, length: 0.2631199131619578, volume: 0.23083749306711035, height: 0.260837542087542}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
