id: syn-4111
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 660
nodes:
- {id: 0, label: LEG_A, length: 0.11935657949833912, volume: 0.0577349146357357, height: 0.1343399148277197}
- {id: 1, label: UNLABELED, length: 0.02322140167417885, volume: 0.0052130848429558195,
  height: 0.024390243902439025}
- {id: 2, label: LEG_A, length: 0.0981237815809669, volume: 0.05721360615144012, height: 0.1465554129225503}
- {id: 3, label: LEG_B, length: 0.02552532775171618, volume: 0.011729440896650595,
  height: 0.019512195121951226}
- {id: 4, label: UNLABELED, length: 0.017274946962170006, volume: 0.008992571354098788,
  height: 0.006097560975609758}
- {id: 5, label: BODY_LEGS, length: 0.21963776424168932, volume: 0.515052782484035,
  height: 0.4939024390243902}
- {id: 6, label: BODY, length: 0.04079759041335347, volume: 0.056952951909292324,
  height: 0.7738821138211381}
- {id: 7, label: ARM_A, length: 0.17047622515911837, volume: 0.06985533689560798,
  height: 0.9001806684733514}
- {id: 8, label: HEAD, length: 0.0754964605940869, volume: 0.09996090186367783, height: 0.8841463414634146}
- {id: 9, label: ARM_B, length: 0.2100899221243808, volume: 0.11729440896650593, height: 0.6660315040650406}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [5, 6]
- [5, 9]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 8]
