id: syn-2186
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 2
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWBODY, length: 0.08922623910713692, volume: 0.21193232413178986,
  height: 0.7291316526610645}
- {id: 1, label: LEG_B, length: 0.2331702665215875, volume: 0.2402790145443752, height: 0.2881458966565349}
- {id: 2, label: LEG_A, length: 0.2516358642153403, volume: 0.23367468091421786, height: 0.2818452380952381}
- {id: 3, label: ARM_B, length: 0.17757630787360842, volume: 0.11375779162956368,
  height: 0.8611367127496157}
- {id: 4, label: BODY, length: 0.0258166247252227, volume: 0.02827248441674087, height: 0.8676190476190476}
- {id: 5, label: HEAD, length: 0.04395410558598667, volume: 0.09965865241911546, height: 0.942857142857143}
- {id: 6, label: ARM_A, length: 0.15353278962498473, volume: 0.07153457999406351,
  height: 0.8881773399014778}
- {id: 7, label: UNLABELED, length: 0.025087802346132823, volume: 0.0008904719501335708,
  height: 0.8228571428571428}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
