# Properties of the paper's propositions and theorems (RapidCheck + GoogleTest).
