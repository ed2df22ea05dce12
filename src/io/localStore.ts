/**
 * A few named records kept in the browser's IndexedDB (no size limit worth
 * the name, unlike localStorage's 5 MB, and writes do not block the page).
 */
const DATABASE = 'hair-studio';
const STORE = 'kept';

function request<T>(r: IDBRequest<T>): Promise<T> {
  return new Promise((resolve, reject) => {
    r.onsuccess = () => resolve(r.result);
    r.onerror = () => reject(r.error ?? new Error('the browser storage failed'));
  });
}

export class LocalStore {
  private db: Promise<IDBDatabase> | null = null;

  private open(): Promise<IDBDatabase> {
    if (!this.db) {
      this.db = new Promise<IDBDatabase>((resolve, reject) => {
        if (typeof indexedDB === 'undefined') {
          reject(new Error('this browser keeps no local storage'));
          return;
        }
        const r = indexedDB.open(DATABASE, 1);
        r.onupgradeneeded = () => r.result.createObjectStore(STORE);
        r.onsuccess = () => resolve(r.result);
        r.onerror = () => reject(r.error ?? new Error('the browser storage could not be opened'));
        r.onblocked = () => reject(new Error('the browser storage is in use by another tab being upgraded'));
      });
      this.db.catch(() => (this.db = null));
    }
    return this.db;
  }

  async get(key: string): Promise<unknown> {
    const db = await this.open();
    return request(db.transaction(STORE, 'readonly').objectStore(STORE).get(key));
  }

  async put(key: string, value: string | object): Promise<void> {
    const db = await this.open();
    const tx = db.transaction(STORE, 'readwrite');
    tx.objectStore(STORE).put(value, key);
    await committed(tx);
  }

  async delete(key: string): Promise<void> {
    const db = await this.open();
    const tx = db.transaction(STORE, 'readwrite');
    tx.objectStore(STORE).delete(key);
    await committed(tx);
  }
}

function committed(tx: IDBTransaction): Promise<void> {
  return new Promise<void>((resolve, reject) => {
    tx.oncomplete = () => resolve();
    tx.onerror = () => reject(tx.error ?? new Error('the browser storage refused the write'));
    tx.onabort = () => reject(tx.error ?? new Error('the browser storage refused the write (it may be full)'));
  });
}
