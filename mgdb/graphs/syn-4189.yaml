id: syn-4189
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 330
nodes:
- {id: 0, label: UNLABELED, length: 0.03723084516019853, volume: 0.0070024239159709135,
  height: 0.9945750452079567}
- {id: 1, label: ARM_B, length: 0.15036590439698924, volume: 0.0882036089415567, height: 0.8781645569620253}
- {id: 2, label: LEG_B, length: 0.22996810171870868, volume: 0.2192297333692432, height: 0.7868087941372418}
- {id: 3, label: ARM_A, length: 0.1779489789690421, volume: 0.11378938863452734, height: 0.7273349298665757}
- {id: 4, label: HEAD, length: 0.07554443986721632, volume: 0.11378938863452734, height: 0.8481012658227847}
- {id: 5, label: LOWBODY, length: 0.07501052371468962, volume: 0.1718287099380555,
  height: 0.6329113924050632}
- {id: 6, label: BODY, length: 0.023003119760446382, volume: 0.028279019660651765,
  height: 0.7341772151898734}
- {id: 7, label: LEG_A, length: 0.23092808641270904, volume: 0.2578777269054673, height: 0.2784810126582279}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 5]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
