import { startTeacher } from './teacher.ts';

// The live classroom's teacher page (classroom.html, docs/classroom.md).
startTeacher(document);
