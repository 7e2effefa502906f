id: syn-3916
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2250
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2250
nodes:
- {id: 0, label: ARM_A, length: 0.19390583209493784, volume: 0.11667971808927173,
  height: 0.7794871794871792}
- {id: 1, label: LEG_A, length: 0.22138416181702883, volume: 0.1403027930044375, height: 0.1799145299145299}
- {id: 2, label: BODY_LEGS, length: 0.16142465514020177, volume: 0.39350039154267813,
  height: 0.6086691086691087}
- {id: 3, label: BODY, length: 0.02725312727421341, volume: 0.0274079874706343, height: 0.8085470085470086}
- {id: 4, label: HEAD, length: 0.08603438198975533, volume: 0.11485251892456277, height: 0.9224194608809992}
- {id: 5, label: LEG_B, length: 0.19814274063358514, volume: 0.13925867919603238,
  height: 0.21924371924371927}
- {id: 6, label: ARM_B, length: 0.11185510105027768, volume: 0.0679979117723832, height: 0.7430869783810959}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
