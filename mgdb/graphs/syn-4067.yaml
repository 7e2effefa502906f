id: syn-4067
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2280
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2280
nodes:
- {id: 0, label: UNLABELED, length: 0.028173124568725297, volume: 0.0012053033346725592,
  height: 0.9925925925925926}
- {id: 1, label: ARM_B, length: 0.16357324454665292, volume: 0.07901432971742334,
  height: 0.8241805023414219}
- {id: 2, label: LEG_B, length: 0.20212386918542732, volume: 0.17249229945091737,
  height: 0.2098765432098766}
- {id: 3, label: BODY, length: 0.015509594052930502, volume: 0.01861524039105397,
  height: 0.6666666666666666}
- {id: 4, label: HEAD, length: 0.07850905939760183, volume: 0.12039641087451453, height: 0.7654320987654323}
- {id: 5, label: LEG_A, length: 0.2039631786440692, volume: 0.16325164055176108, height: 0.2212212212212212}
- {id: 6, label: BODY_LEGS, length: 0.1247011689585552, volume: 0.3390920048212133,
  height: 0.5370370370370372}
- {id: 7, label: ARM_A, length: 0.1834467606460377, volume: 0.10593277085844383, height: 0.8193415637860082}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [5, 6]
- [6, 7]
