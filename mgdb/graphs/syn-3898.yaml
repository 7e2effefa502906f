id: syn-3898
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1710
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1710
nodes:
- {id: 0, label: BODY_LEGS, length: 0.14169999153592489, volume: 0.35617734522844013,
  height: 0.5776862026862026}
- {id: 1, label: ARM_B, length: 0.18271521123076218, volume: 0.10962422276290888,
  height: 0.8475643130815544}
- {id: 2, label: LEG_A, length: 0.21008814693189626, volume: 0.15706947823736145,
  height: 0.20360195360195357}
- {id: 3, label: LEG_B, length: 0.20524464646422713, volume: 0.15963773992971073,
  height: 0.2114661654135338}
- {id: 4, label: BODY, length: 0.015676724187644774, volume: 0.02338469856718032,
  height: 0.7486772486772487}
- {id: 5, label: HEAD, length: 0.08188347411511718, volume: 0.113544201135442, height: 0.8511904761904762}
- {id: 6, label: ARM_A, length: 0.1626918055344275, volume: 0.08056231413895647, height: 0.8699294532627866}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 4]
- [2, 3]
- [4, 5]
- [4, 6]
- [5, 6]
