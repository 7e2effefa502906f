id: syn-3887
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1470
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1470
nodes:
- {id: 0, label: ARM_B, length: 0.10221180013497486, volume: 0.0787958115183246, height: 0.6829954954954954}
- {id: 1, label: LEG_B, length: 0.2584256487135719, volume: 0.2511780104712042, height: 0.2925969447708578}
- {id: 2, label: LOWBODY, length: 0.04979017585745201, volume: 0.10026178010471203,
  height: 0.6496496496496496}
- {id: 3, label: LEG_A, length: 0.2629410630606039, volume: 0.24031413612565444, height: 0.27899774774774777}
- {id: 4, label: BODY, length: 0.03015337585844703, volume: 0.0362565445026178, height: 0.7423423423423423}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.11690422413220028, volume: 0.19201570680628272,
  height: 0.8851351351351352}
- {id: 6, label: ARM_A, length: 0.17957371224274998, volume: 0.10117801047120419,
  height: 0.7147147147147148}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
