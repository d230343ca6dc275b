// Forbidden: src/extra/ is not a module of the table.
