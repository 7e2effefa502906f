id: syn-4015
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 900
nodes:
- {id: 0, label: LEG_B, length: 0.23034533500497753, volume: 0.2222222222222222, height: 0.3707403055229143}
- {id: 1, label: BODY_LEGS, length: 0.10631138469819812, volume: 0.2821266691167463,
  height: 0.8623188405797102}
- {id: 2, label: LEG_A, length: 0.23168646342921614, volume: 0.17334313365184367,
  height: 0.3592995169082126}
- {id: 3, label: ARM_B, length: 0.1665373512991356, volume: 0.11221364694352566, height: 0.7403381642512078}
- {id: 4, label: BODY, length: 0.01645374679593047, volume: 0.012250398137939482,
  height: 0.9371980676328502}
- {id: 5, label: HEAD, length: 0.10136893597269327, volume: 0.1184613499938748, height: 0.9646739130434783}
- {id: 6, label: ARM_A, length: 0.14729678279984904, volume: 0.07938257993384785,
  height: 0.773156899810964}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
