id: syn-1002
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1781319783066309, volume: 0.0978995763093843, height: 0.873054873054873}
- {id: 1, label: BODY, length: 0.06000482159507387, volume: 0.03542774722798161, height: 0.7671517671517672}
- {id: 2, label: LOWBODY, length: 0.06555692324015931, volume: 0.13513026232759398,
  height: 0.6698841698841699}
- {id: 3, label: LEG_B, length: 0.23807525981111266, volume: 0.2794555124853511, height: 0.2846463484761356}
- {id: 4, label: HEAD, length: 0.08558247597429595, volume: 0.1281889479852159, height: 0.8910969793322733}
- {id: 5, label: ARM_A, length: 0.1794710394830805, volume: 0.0981700171279185, height: 0.8714168714168715}
- {id: 6, label: LEG_A, length: 0.19317750158964675, volume: 0.2257279365365546, height: 0.4512802275960172}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 6]
- [4, 5]
