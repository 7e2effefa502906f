id: syn-4317
topology: ARM*2+BODY+BODY_LEGS/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 540
nodes:
- {id: 0, label: UNLABELED, length: 0.027795530238021303, volume: 0.000762970498474059,
  height: 0.7068493150684931}
- {id: 1, label: ARM_B, length: 0.14168473041143614, volume: 0.10528992878942015,
  height: 0.7121798689696247}
- {id: 2, label: BODY, length: 0.10218188465259494, volume: 0.1726856561546287, height: 0.8894037066881546}
- {id: 3, label: BODY_LEGS, length: 0.502648116333435, volume: 0.41480162767039674,
  height: 0.23603793466807166}
- {id: 4, label: LOWBODY, length: 0.09104711947252622, volume: 0.22100712105798578,
  height: 0.644439967767929}
- {id: 5, label: ARM_A, length: 0.1346426188919863, volume: 0.08545269582909461, height: 0.7008636092912448}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
