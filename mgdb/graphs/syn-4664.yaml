id: syn-4664
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 825
nodes:
- {id: 0, label: LEG_A, length: 0.217793868473742, volume: 0.17927382753403934, height: 0.24552160168598527}
- {id: 1, label: ARM_A, length: 0.18617207819643247, volume: 0.11452344931921331,
  height: 0.8517408675799087}
- {id: 2, label: LOWBODY, length: 0.12870120762196777, volume: 0.29757942511346447,
  height: 0.6374014113740141}
- {id: 3, label: LEG_B, length: 0.205766536792737, volume: 0.18388804841149772, height: 0.24513338139870225}
- {id: 4, label: BODY, length: 0.01989656383699046, volume: 0.031391830559757944,
  height: 0.8139269406392694}
- {id: 5, label: HEAD, length: 0.06906580845858382, volume: 0.11308623298033282, height: 0.9178082191780821}
- {id: 6, label: ARM_B, length: 0.1726039366195467, volume: 0.0802571860816944, height: 0.8568272205037559}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
