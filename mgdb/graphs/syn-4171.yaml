id: syn-4171
topology: ARM+BODY+BODY_ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1170
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1170
nodes:
- {id: 0, label: LOWARM_A, length: 0.042605583657281815, volume: 0.010389285267242455,
  height: 0.5531189083820663}
- {id: 1, label: ARM_A, length: 0.08915931321701803, volume: 0.09037426461384401,
  height: 0.7043859649122807}
- {id: 2, label: LEG_A, length: 0.1769357253400025, volume: 0.07835774189510576, height: 0.17105263157894737}
- {id: 3, label: LEG_B, length: 0.07071213683265208, volume: 0.09913631242959067,
  height: 0.43421052631578944}
- {id: 4, label: LEG_A, length: 0.06718219204628803, volume: 0.015396169733383397,
  height: 0.32894736842105265}
- {id: 5, label: BODY, length: 0.05450560013811238, volume: 0.06922017774439854, height: 0.5597587719298246}
- {id: 6, label: BODY_ARM, length: 0.08703171104407245, volume: 0.193891600951308,
  height: 0.6387061403508771}
- {id: 7, label: HEAD_UPARMS_BODY, length: 0.10523634488812195, volume: 0.20102641131555885,
  height: 0.8747807017543858}
- {id: 8, label: LOWBODY, length: 0.013758037476307355, volume: 0.010764801602203028,
  height: 0.5263157894736842}
- {id: 9, label: LOWBODY, length: 0.026126230929160797, volume: 0.035173363374640124,
  height: 0.5131578947368421}
- {id: 10, label: LEG_B, length: 0.06708957684133836, volume: 0.07923394667668042,
  height: 0.40789473684210525}
- {id: 11, label: LEG_A, length: 0.16659696319460074, volume: 0.07159844786581548,
  height: 0.16325536062378165}
- {id: 12, label: LOWARM_B, length: 0.03306058439504369, volume: 0.04543747653022905,
  height: 0.48120300751879697}
edges:
- [0, 1]
- [0, 5]
- [1, 5]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 8]
- [4, 10]
- [4, 11]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [8, 9]
- [9, 10]
- [9, 12]
- [10, 11]
- [10, 12]
