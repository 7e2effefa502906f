id: syn-4570
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 735
nodes:
- {id: 0, label: ARM_A, length: 0.16868935176969818, volume: 0.08409070855025148,
  height: 0.7863984674329502}
- {id: 1, label: BODY, length: 0.07919597663964832, volume: 0.20824141886526076, height: 0.6666666666666666}
- {id: 2, label: UNLABELED, length: 0.014132140378351341, volume: 0.006617841701226507,
  height: 0.7777777777777777}
- {id: 3, label: HEAD, length: 0.08926929193742053, volume: 0.12247419041736522, height: 0.8958333333333334}
- {id: 4, label: ARM_B, length: 0.1712254071996597, volume: 0.1166504897202859, height: 0.8472222222222221}
- {id: 5, label: LEG_A, length: 0.24493492266765937, volume: 0.22959498808788498,
  height: 0.2730429292929292}
- {id: 6, label: LEG_B, length: 0.23255290940756265, volume: 0.23233036265772525,
  height: 0.2657407407407407}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [5, 6]
