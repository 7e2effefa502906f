id: syn-3375
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c3
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 0
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1469868576514778, volume: 0.08608504228942186, height: 0.8307738632941887}
- {id: 1, label: LOWBODY, length: 0.02044913844564769, volume: 0.013961302282470165,
  height: 0.785569105691057}
- {id: 2, label: HEAD_UPARM, length: 0.07853132765220251, volume: 0.16446529950179584,
  height: 0.908028455284553}
- {id: 3, label: LOWBODY, length: 0.0744376833438518, volume: 0.1685783802572124,
  height: 0.6587757054041129}
- {id: 4, label: BODY, length: 0.039052422964392534, volume: 0.02183987950411308,
  height: 0.8530778164924506}
- {id: 5, label: LEG_B, length: 0.2376345335833333, volume: 0.2346193952033368, height: 0.2763414634146342}
- {id: 6, label: ARM_A, length: 0.1076864794102479, volume: 0.0881126173096976, height: 0.8372135994087214}
- {id: 7, label: LEG_A, length: 0.2283482939728348, volume: 0.2178774186073456, height: 0.2589670014347202}
- {id: 8, label: UNLABELED, length: 0.0180610839386842, volume: 0.0008689607229753214,
  height: 0.9004065040650406}
- {id: 9, label: UNLABELED, length: 0.03023692414941642, volume: 0.0022013671648708146,
  height: 0.9051490514905148}
- {id: 10, label: UNLABELED, length: 0.01857525488791101, volume: 0.0013903371567605145,
  height: 0.8932926829268293}
edges:
- [0, 1]
- [0, 3]
- [0, 6]
- [0, 10]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 8]
- [4, 9]
- [5, 7]
- [6, 10]
- [8, 9]
- [8, 10]
- [9, 10]
