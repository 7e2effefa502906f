id: syn-3369
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.12879227498410703, volume: 0.0846140153088471, height: 0.6841463414634145}
- {id: 1, label: HEAD_UPARM, length: 0.09929434147089289, volume: 0.17611107814632412,
  height: 0.889602053915276}
- {id: 2, label: BODY, length: 0.03799477396355247, volume: 0.035245950275915275,
  height: 0.7149390243902438}
- {id: 3, label: LEG_B, length: 0.26502821557242845, volume: 0.24328012816709194,
  height: 0.2756605691056911}
- {id: 4, label: LOWBODY, length: 0.05073958068186458, volume: 0.04723194683439151,
  height: 0.6256097560975609}
- {id: 5, label: ARM_A, length: 0.11170048729449594, volume: 0.11416365038865486,
  height: 0.7426187419768936}
- {id: 6, label: LOWBODY, length: 0.05525286918448671, volume: 0.0955912893846793,
  height: 0.6158536585365854}
- {id: 7, label: LEG_A, length: 0.2511974568481718, volume: 0.20376194149409604, height: 0.2748983739837399}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 6]
- [3, 7]
- [4, 6]
- [6, 7]
