id: syn-0199
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.10154267101287161, volume: 0.0974025974025974, height: 0.7131849315068494}
- {id: 1, label: LEG_B, length: 0.26138356376097555, volume: 0.23437028088190878,
  height: 0.40288022479803315}
- {id: 2, label: BODY, length: 0.053163779955105045, volume: 0.06493506493506494,
  height: 0.6854388635210554}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.10627676703068246, volume: 0.20824524312896406,
  height: 0.882800608828006}
- {id: 4, label: LOWBODY, length: 0.024058467731159522, volume: 0.035940803382663845,
  height: 0.5970319634703196}
- {id: 5, label: LOWBODY, length: 0.076071547911633, volume: 0.042887345212926614,
  height: 0.6076864535768645}
- {id: 6, label: LEG_A, length: 0.2800883120675372, volume: 0.23014195107218363, height: 0.26891006551518754}
- {id: 7, label: ARM_A, length: 0.09741489053003557, volume: 0.08607671398369073,
  height: 0.714041095890411}
edges:
- [0, 2]
- [0, 3]
- [0, 7]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 7]
- [4, 5]
- [4, 6]
