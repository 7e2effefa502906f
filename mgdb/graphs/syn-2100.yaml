id: syn-2100
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_clasped
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
nodes:
- {id: 0, label: ARM_B, length: 0.13817610822307336, volume: 0.0982704971416166, height: 0.7873141351402222}
- {id: 1, label: LEG_B, length: 0.2425307297390655, volume: 0.23474925826760254, height: 0.2683982683982684}
- {id: 2, label: LOWARM_A, length: 0.09341457351880846, volume: 0.03719516607569289,
  height: 0.8371813371813374}
- {id: 3, label: BODY, length: 0.08108631819661191, volume: 0.18025906360807584, height: 0.6827801827801829}
- {id: 4, label: HEAD, length: 0.06408543236030195, volume: 0.13047253781026122, height: 0.9140383426097711}
- {id: 5, label: LEG_A, length: 0.2425307297390655, volume: 0.22396700195383168, height: 0.2683982683982684}
- {id: 6, label: ARM_A, length: 0.13817610822307336, volume: 0.09508647514291917,
  height: 0.7873141351402222}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
