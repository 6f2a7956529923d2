"""The object vocabulary, the room types, their target classes and the class splits.

Everything here is data taken from the paper and its released code (docs/design.md §3):
the 22 target classes by room type, the 18/4 and 14/8 zero-shot splits and the four
cross-scene settings. Class names are AI2-THOR object types. The index of a class in
`VOCABULARY` is its class id everywhere in cirn-mj (detections, caches, embeddings).
"""

from __future__ import annotations

from dataclasses import dataclass

from cirn_mj.core.errors import unknown

ROOM_TYPES: tuple[str, ...] = ("kitchen", "living_room", "bedroom", "bathroom")

TARGETS: dict[str, tuple[str, ...]] = {
    "kitchen": ("Toaster", "Spatula", "Bread", "Mug", "CoffeeMachine", "Apple"),
    "living_room": ("Painting", "Laptop", "Television", "RemoteControl", "Vase", "ArmChair"),
    "bedroom": ("Blinds", "DeskLamp", "Pillow", "AlarmClock", "CD"),
    "bathroom": ("Mirror", "ToiletPaper", "SoapBar", "Towel", "SprayBottle"),
}

# Classes besides the targets that scenes of a room type may hold: large fixtures placed
# against walls or in the open, and small objects placed on their surfaces. A class may
# belong to several room types (a Book in a living room and in a bedroom).
FIXTURES: dict[str, tuple[str, ...]] = {
    "kitchen": ("CounterTop", "Cabinet", "Fridge", "StoveBurner", "Sink", "Microwave",
                "DiningTable", "Chair", "GarbageCan", "Shelf", "Window", "LightSwitch"),
    "living_room": ("Sofa", "CoffeeTable", "TVStand", "Shelf", "ShelvingUnit", "SideTable",
                    "FloorLamp", "HousePlant", "Ottoman", "GarbageCan", "Window", "LightSwitch",
                    "Desk", "Chair"),
    "bedroom": ("Bed", "Dresser", "Desk", "SideTable", "Chair", "Shelf", "LaundryHamper",
                "GarbageCan", "Window", "LightSwitch", "FloorLamp", "Mirror"),
    "bathroom": ("Toilet", "Sink", "Bathtub", "ShowerGlass", "TowelHolder", "HandTowelHolder",
                 "ToiletPaperHanger", "GarbageCan", "Shelf", "Window", "LightSwitch", "Cabinet"),
}

SMALL_OBJECTS: dict[str, tuple[str, ...]] = {
    "kitchen": ("Bowl", "Plate", "Cup", "Pan", "Pot", "Kettle", "Knife", "Fork", "Spoon",
                "ButterKnife", "Ladle", "Egg", "Tomato", "Potato", "Lettuce", "SaltShaker",
                "PepperShaker", "WineBottle", "Bottle", "DishSponge", "PaperTowelRoll",
                "SoapBottle", "CellPhone", "HousePlant", "Book"),
    "living_room": ("Book", "Newspaper", "Statue", "Box", "KeyChain", "CreditCard",
                    "Candle", "TissueBox", "Watch", "Bowl", "CellPhone", "Pillow",
                    "WateringCan", "Plate", "Cup"),
    "bedroom": ("Book", "CellPhone", "Laptop", "Pen", "Pencil", "KeyChain", "CreditCard",
                "TeddyBear", "BaseballBat", "BasketBall", "TennisRacket", "Mug", "Bowl",
                "Candle", "TissueBox", "Watch", "Box", "Dumbbell", "Vase", "Cloth"),
    "bathroom": ("SoapBottle", "Candle", "ScrubBrush", "Plunger", "HandTowel", "TissueBox",
                 "Cloth", "DishSponge", "Bottle", "Cup", "PaperTowelRoll", "Watch"),
}

# Classes in the detection vocabulary that no generator places yet; they keep the
# vocabulary at AI2-THOR's breadth so that open-vocabulary agents see realistic distractors
# once future scenes hold them, and their embeddings are shipped all the same.
_EXTRA: tuple[str, ...] = ("AluminumFoil", "Boots", "Curtains", "Desktop", "DogBed",
                           "Drawer", "Faucet", "Footstool", "GarbageBag", "Lamp",
                           "Poster", "Safe", "ShowerCurtain", "ShowerHead", "Stool",
                           "VacuumCleaner", "RoomDecor", "Sponge")


def _ordered_union(*groups) -> tuple[str, ...]:
    seen: dict[str, None] = {}
    for group in groups:
        for names in (group.values() if isinstance(group, dict) else [group]):
            for name in names:
                seen.setdefault(name, None)
    return tuple(seen)


# The 22 targets come first, in the paper's order, so that their ids are stable.
VOCABULARY: tuple[str, ...] = _ordered_union(TARGETS, FIXTURES, SMALL_OBJECTS, _EXTRA)
CLASS_ID: dict[str, int] = {name: i for i, name in enumerate(VOCABULARY)}
ALL_TARGETS: tuple[str, ...] = _ordered_union(TARGETS)


def class_id(name: str) -> int:
    """The vocabulary index of a class; an unknown name is a `CirnError`."""
    try:
        return CLASS_ID[name]
    except KeyError:
        raise unknown("object class", name, VOCABULARY) from None


def targets_of(room_types) -> tuple[str, ...]:
    """The target classes of a scene whose rooms have `room_types` (one room's, or a house's
    several), in the taxonomy's order."""
    types = set(room_types)
    return tuple(c for t in TARGETS if t in types for c in TARGETS[t])


def check_room_type(room_type: str) -> str:
    if room_type not in ROOM_TYPES:
        raise unknown("room type", room_type, ROOM_TYPES)
    return room_type


def room_classes(room_type: str) -> tuple[str, ...]:
    """Every class that scenes of this room type may hold (targets first)."""
    check_room_type(room_type)
    return _ordered_union(TARGETS[room_type], FIXTURES[room_type], SMALL_OBJECTS[room_type])


@dataclass(frozen=True)
class ClassSplit:
    """Which target classes are trained on and which are held out, per room type.

    `train[room]` are the target classes used as goals in training scenes of `room`;
    `test[room]` the goal classes at test time ("unseen" for zero-shot splits). For a
    cross-scene split only one room type trains and another one tests.
    """

    name: str
    train: dict[str, tuple[str, ...]]
    test: dict[str, tuple[str, ...]]

    @property
    def unseen(self) -> tuple[str, ...]:
        """Target classes that are never goals in training."""
        trained = {c for cs in self.train.values() for c in cs}
        return tuple(c for c in ALL_TARGETS if c not in trained)

    @property
    def seen(self) -> tuple[str, ...]:
        return tuple(c for cs in self.train.values() for c in cs)


def _zero_shot(name: str, unseen: tuple[str, ...]) -> ClassSplit:
    train = {r: tuple(c for c in TARGETS[r] if c not in unseen) for r in ROOM_TYPES}
    test = {r: tuple(c for c in TARGETS[r] if c in unseen) for r in ROOM_TYPES}
    return ClassSplit(name, train, test)


def _cross_scene(train_room: str, test_room: str) -> ClassSplit:
    return ClassSplit(f"{train_room}->{test_room}", {train_room: TARGETS[train_room]},
                      {test_room: TARGETS[test_room]})


SPLITS: dict[str, ClassSplit] = {
    s.name: s
    for s in (
        _zero_shot("18/4", ("Toaster", "Laptop", "Pillow", "ToiletPaper")),
        _zero_shot("14/8", ("Apple", "Toaster", "Television", "Laptop", "AlarmClock",
                            "Pillow", "ToiletPaper", "Mirror")),
        _cross_scene("kitchen", "bedroom"),
        _cross_scene("kitchen", "living_room"),
        _cross_scene("living_room", "bathroom"),
        _cross_scene("living_room", "kitchen"),
    )
}


def get_split(name: str) -> ClassSplit:
    try:
        return SPLITS[name]
    except KeyError:
        raise unknown("class split", name, SPLITS) from None
